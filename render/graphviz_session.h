// The one place that talks to libgvc/libcgraph directly: a graph plus its layout context,
// owned together, and the attribute setter that hides cgraph's char* casts. Only render/*.cpp
// include this header; everything public in render/ speaks plain data (graph_layout.h).
//
// Thread safety: Graphviz 2.43 keeps layout state in globals (neato's dimension and
// parameters, dot's rank arrays, the error channel), so two layouts on two threads corrupt each
// other even with separate GVC_t contexts. A GraphvizSession therefore holds a process-wide
// mutex for its whole life: layouts may run on any worker thread (never the UI thread: they
// can take seconds), one at a time.
//
// One context for the whole process, never freed: the pango text plugin of 2.43 caches a
// pointer to the last font name it measured, a string the context owns, so a second context
// made after the first was freed reads freed memory (AddressSanitizer caught it in our tests).
#pragma once

#include <gvc.h>

#include <functional>
#include <mutex>
#include <string>

namespace sg {

class GraphvizSession {
 public:
  // A new, empty directed graph named name. Errors Graphviz reports from now on are collected
  // (not printed) and returned by errors().
  explicit GraphvizSession(const std::string& name);
  ~GraphvizSession();
  GraphvizSession(const GraphvizSession&) = delete;
  GraphvizSession& operator=(const GraphvizSession&) = delete;

  Agraph_t* graph() const { return graph_; }

  // agnode/agedge/agsubg with std::string names (creating them when absent).
  Agnode_t* node(const std::string& name);
  Agedge_t* edge(Agnode_t* tail, Agnode_t* head);
  Agraph_t* subgraph(const std::string& name);

  // Runs the layout engine ("dot", "neato", "sfdp", "nop", ...). Throws std::runtime_error
  // with Graphviz's own messages when it fails.
  void layout(const std::string& engine);
  bool laid_out() const { return laid_out_; }

  // Renders the laid-out graph to memory in a Graphviz output format ("png", "svg", "dot").
  std::string render(const std::string& format);

  // Graphviz messages (warnings and errors) collected since the session began.
  std::string errors() const;

 private:
  std::unique_lock<std::mutex> lock_;
  GVC_t* context_ = nullptr;
  Agraph_t* graph_ = nullptr;
  bool laid_out_ = false;
};

// Parses DOT text (Graphviz's own output, say) into a graph and hands it to visit, under the
// session's lock (cgraph's parser keeps its state in globals). Throws std::runtime_error when
// the text does not parse.
void read_dot(const std::string& text, const std::function<void(Agraph_t*)>& visit);
// The attribute's value, or "" when the object has none.
std::string attribute(void* object, const char* name);

// agsafeset(object, name, value, "") without the casts: cgraph 2.43 takes char* for strings
// it never modifies.
void set_attribute(void* object, const char* name, const std::string& value);
// An HTML-like label (html without the outer <> that DOT text would put around it).
void set_html_attribute(void* object, const char* name, const std::string& html);
// A number as an attribute value: three decimals, the precision of Graphviz's own output in
// points and inches.
std::string attribute_number(double x);
// The default of an attribute for every node (kind AGNODE), edge (AGEDGE) or the graph (AGRAPH).
void set_default_attribute(Agraph_t* graph, int kind, const char* name, const std::string& value);

}  // namespace sg
