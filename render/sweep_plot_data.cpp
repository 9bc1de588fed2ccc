#include "render/sweep_plot_data.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "core/experiment/sweep_parameters.h"
#include "keyframes/io/json_fields.h"

namespace sg {

namespace {

struct Axis {
  std::string name;
  std::vector<double> values;
};

struct SummaryEntry {
  std::vector<std::size_t> value_index;  // per axis
  std::size_t condition = 0;
  double ratio_percent = std::numeric_limits<double>::quiet_NaN();
};

std::string value_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<Axis> read_axes(const JsonObject& root) {
  const JsonArray list = root.get("axes").array("an array of axes");
  std::vector<Axis> axes;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const JsonObject a = list[i].object();
    axes.push_back({a.get("name").non_empty_string(), a.get("values").array().numbers()});
    if (axes.back().values.empty()) a.fail("axis \"" + axes.back().name + "\" has no values");
  }
  return axes;
}

// The summary entry's position among the axes' values and the conditions; exact matches,
// since sweep_json writes the same doubles in both places.
SummaryEntry read_entry(const JsonField& field, const std::vector<Axis>& axes,
                        const std::vector<std::string>& conditions) {
  const JsonObject s = field.object();
  SummaryEntry e;
  const JsonArray values = s.get("values").array();
  values.expect_size(axes.size(), "the sweep has " + std::to_string(axes.size()) + " axes");
  const std::vector<double> v = values.numbers();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    std::size_t k = 0;
    while (k < axes[a].values.size() && axes[a].values[k] != v[a]) ++k;
    if (k == axes[a].values.size())
      values[a].fail(value_text(v[a]) + " is not one of the values of axis \"" + axes[a].name +
                     "\"");
    e.value_index.push_back(k);
  }
  const JsonField condition = s.get("condition");
  const std::string c = condition.string();
  while (e.condition < conditions.size() && conditions[e.condition] != c) ++e.condition;
  if (e.condition == conditions.size())
    condition.fail("condition \"" + c + "\" is not in \"conditions\"");
  const JsonField ratio = s.get("v_ratio");
  if (!ratio.json().is_null()) e.ratio_percent = 100 * ratio.number();
  return e;
}

// Lines of the plot against axis `along`: condition-major, then the other axes' values as a
// mixed-radix number (the first axis slowest), as the sweep orders its cells.
SweepPlotData plot_along(std::size_t along, const std::vector<Axis>& axes,
                         const std::vector<std::string>& conditions,
                         const std::vector<SummaryEntry>& entries) {
  SweepPlotData plot;
  plot.parameter = axes[along].name;
  if (const SweepParameter* p = find_sweep_parameter(plot.parameter)) plot.unit = p->unit;
  std::size_t combinations = 1;
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (a != along) combinations *= axes[a].values.size();
  const std::vector<double>& x = axes[along].values;
  for (const std::string& condition : conditions) {
    for (std::size_t combination = 0; combination < combinations; ++combination) {
      SweepLine line{condition, x, std::vector<double>(x.size(), std::nan(""))};
      // Decode the combination, last axis fastest, and name the values in axis order.
      std::vector<std::size_t> index(axes.size(), 0);
      std::size_t rest = combination;
      for (std::size_t a = axes.size(); a-- > 0;) {
        if (a == along) continue;
        index[a] = rest % axes[a].values.size();
        rest /= axes[a].values.size();
      }
      for (std::size_t a = 0; a < axes.size(); ++a)
        if (a != along)
          line.label += ", " + axes[a].name + "=" + value_text(axes[a].values[index[a]]);
      plot.lines.push_back(std::move(line));
    }
  }
  for (const SummaryEntry& e : entries) {
    std::size_t combination = 0;
    for (std::size_t a = 0; a < axes.size(); ++a)
      if (a != along) combination = combination * axes[a].values.size() + e.value_index[a];
    plot.lines[e.condition * combinations + combination].ratio_percent[e.value_index[along]] =
        e.ratio_percent;
  }
  return plot;
}

}  // namespace

std::vector<SweepPlotData> sweep_plots_from_json(const nlohmann::json& sweep,
                                                 const std::string& file_label) {
  const JsonInput input(sweep, file_label);
  const JsonObject root = json_root_object(input, "sweep");
  check_json_format(root, "sweep", "sensegraph-sweep", 1);
  const std::vector<Axis> axes = read_axes(root);
  const std::vector<std::string> conditions = root.get("conditions").array().strings();
  const JsonArray summary = root.get("summary").array("an array of summary entries");
  std::vector<SummaryEntry> entries;
  for (std::size_t i = 0; i < summary.size(); ++i)
    entries.push_back(read_entry(summary[i], axes, conditions));
  std::vector<SweepPlotData> plots;
  for (std::size_t a = 0; a < axes.size(); ++a)
    plots.push_back(plot_along(a, axes, conditions, entries));
  return plots;
}

std::vector<SweepPlotData> severity_plots_from_json(const nlohmann::json& sweep,
                                                    const std::string& file_label) {
  std::vector<SweepPlotData> out;
  // Shape and values are checked by the reader of the parameter plots first.
  sweep_plots_from_json(sweep, file_label);
  if (!sweep.at("axes").empty()) return out;
  struct Point {
    double open_loop = 0, ratio = 0;
  };
  std::map<std::string, Point> by_condition;
  for (const nlohmann::json& e : sweep.at("summary")) {
    const nlohmann::json& r = e.at("v_ratio");
    by_condition[e.at("condition").get<std::string>()] = {
        e.at("open_loop_v_cm_s").at("mean").get<double>(),
        r.is_null() ? std::numeric_limits<double>::quiet_NaN() : 100.0 * r.get<double>()};
  }
  const auto flat = by_condition.find("flat");
  if (flat == by_condition.end() || !(flat->second.open_loop > 0)) return out;
  const auto loss = [&](const Point& p) {
    return 100.0 * (1.0 - p.open_loop / flat->second.open_loop);
  };
  std::map<std::string, std::vector<std::pair<double, double>>> families;  // (loss, ratio)
  for (const auto& [condition, point] : by_condition) {
    if (condition == "flat" || condition.find(',') != std::string::npos) continue;
    std::string family = condition.substr(0, condition.find_first_of("=:"));
    if (family == "rough") family = "roughness";
    if (family == "noise") continue;
    families[family].push_back({loss(point), point.ratio});
  }
  SweepPlotData plot;
  plot.parameter = "the open-loop's own loss";
  plot.unit = "% of its flat-ground speed";
  for (auto& [family, points] : families) {
    points.push_back({0.0, flat->second.ratio});
    std::sort(points.begin(), points.end());
    SweepLine line;
    line.label = family;
    for (const auto& [x, ratio] : points) {
      line.x.push_back(x);
      line.ratio_percent.push_back(ratio);
    }
    plot.lines.push_back(std::move(line));
  }
  if (!plot.lines.empty()) out.push_back(std::move(plot));
  return out;
}

}  // namespace sg
