// The plain comma-separated text of other tools' motion files (Webots .motion, CSV tables):
// numbered lines and their fields, and strict numbers, shared by their readers.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

// One line of a text, 1-based, without its line break ("\n" or "\r\n").
struct TextLine {
  int number = 0;
  std::string_view text;
};

// The lines of text that hold more than spaces and tabs, in order, each with its line number.
std::vector<TextLine> non_blank_lines(std::string_view text);

// The fields of a line split at every comma, each without the spaces and tabs around it.
// "a, b,,c" gives "a", "b", "", "c".
std::vector<std::string_view> comma_fields(std::string_view line);

// The field as a finite number in the C locale's syntax ("1.5", "-2e-3"; no "+", no "0x",
// nothing after it), or nullopt.
std::optional<double> finite_number(std::string_view field);

}  // namespace sg
