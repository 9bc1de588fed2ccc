#include "core/experiment/paper_report.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/experiment/sign_test.h"

namespace sg {

namespace {

struct Stats {
  double mean = 0, sd = 0;
  int n = 0, failed = 0;
};

Stats stats_of(const std::vector<RunResult>& runs, double RunResult::*field) {
  Stats s;
  for (const RunResult& r : runs) {
    if (!r.ok) {
      ++s.failed;
      continue;
    }
    s.mean += r.*field;
    ++s.n;
  }
  if (s.n == 0) return s;
  s.mean /= s.n;
  for (const RunResult& r : runs)
    if (r.ok) s.sd += (r.*field - s.mean) * (r.*field - s.mean);
  s.sd = s.n > 1 ? std::sqrt(s.sd / (s.n - 1)) : 0.0;
  return s;
}

std::string fmt(const Stats& s, int digits = 2) {
  char buf[96];
  if (s.n == 0) return "failed";
  if (s.n > 1)
    std::snprintf(buf, sizeof buf, "%.*f ± %.*f", digits, s.mean, digits, s.sd);
  else
    std::snprintf(buf, sizeof buf, "%.*f", digits, s.mean);
  std::string out = buf;
  if (s.failed) out += " (" + std::to_string(s.failed) + " failed)";
  return out;
}

std::string ratio(double a, double b) {
  if (!(a > 0)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f %%", 100.0 * b / a);
  return buf;
}

nlohmann::json runs_json(const std::vector<RunResult>& runs) {
  nlohmann::json a = nlohmann::json::array();
  // v(t) of every run is kept (not the COM trajectory: 2,400 points per run is enough for the
  // velocity plots, and results.json stays a few megabytes).
  for (const RunResult& r : runs) {
    nlohmann::json j = r.to_json(false);
    j["sample_period_s"] = r.sample_period_s;
    j["velocity_cm_s"] = r.velocity_cm_s;
    a.push_back(std::move(j));
  }
  return a;
}

// "seeds 101-105", "seed 101": the condition runs' seeds, held out from the robustness study.
std::string seed_range(const PaperProtocol& p) {
  if (p.seeds <= 1) return "seed " + std::to_string(p.first_seed);
  return "seeds " + std::to_string(p.first_seed) + "–" + std::to_string(p.first_seed + p.seeds - 1);
}

// The pairs (same seed, both runs completed) of one measure between two modes, a then b.
SignTest sign_test_between(const std::vector<RunResult>& a_runs,
                           const std::vector<RunResult>& b_runs, double RunResult::*field) {
  std::vector<double> a, b;
  for (std::size_t i = 0; i < a_runs.size() && i < b_runs.size(); ++i) {
    if (!a_runs[i].ok || !b_runs[i].ok) continue;
    a.push_back(a_runs[i].*field);
    b.push_back(b_runs[i].*field);
  }
  return paired_sign_test(a, b);
}

// Open-loop then graph.
SignTest sign_test_of(const ConditionRuns& c, double RunResult::*field) {
  return sign_test_between(c.open_loop, c.graph, field);
}

std::string sign_test_text(const SignTest& t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%d of %d, p = %.3g", t.wins, t.wins + t.losses + t.ties,
                t.p_two_sided);
  return buf;
}

// "| label | a | b |" for every condition and then the noise row; cells(c) gives a and b.
template <class Cells>
void append_two_cell_rows(std::string& md, const PaperResults& r, Cells cells) {
  auto row = [&](const ConditionRuns& c) {
    const auto [a, b] = cells(c);
    md += "| " + c.label + " | " + a + " | " + b + " |\n";
  };
  for (const ConditionRuns& c : r.conditions) row(c);
  row(r.noise);
}

// The sensory-feedback baseline (Sec. IV): its forward progress and roll, and paired by seed
// against open-loop and against the graph. Nothing when the results have no reflex runs.
void append_reflex_section(std::string& md, const PaperResults& r) {
  bool any = false;
  for (const ConditionRuns& c : r.conditions) any = any || !c.reflex.empty();
  if (!any) return;
  md +=
      "\nReflex baseline without a graph (torso attitude reflexes on the key-frames, Sec. IV; "
      "one setting of gains, chosen on seeds 1–5), paired by seed (sign test, two-sided):\n\n"
      "| condition | reflex forward, m | reflex roll variance, rad² | reflex faster than "
      "open-loop (v) | graph faster than reflex (v) |\n|---|---|---|---|---|\n";
  for (const ConditionRuns& c : r.conditions) {
    if (c.reflex.empty()) continue;
    // += one cell at a time: GCC 12 gives a false -Wrestrict on long a + b + c chains.
    md += "| " + c.label;
    md += " | " + fmt(stats_of(c.reflex, &RunResult::forward_progress_m));
    md += " | " + fmt(stats_of(c.reflex, &RunResult::roll_variance_rad2), 4);
    md += " | " +
          sign_test_text(sign_test_between(c.open_loop, c.reflex, &RunResult::mean_velocity_cm_s));
    md += " | " +
          sign_test_text(sign_test_between(c.reflex, c.graph, &RunResult::mean_velocity_cm_s));
    md += " |\n";
  }
}

}  // namespace

std::string paper_results_markdown(const PaperResults& r) {
  std::string md;
  char buf[512];
  const PaperProtocol& p = r.protocol;
  md += "# sensegraph: the paper's experiments (Sec. III)\n\n";
  std::snprintf(buf, sizeof buf,
                "Protocol%s: graph from %d open-loop executions (periods) on flat ground, Delta = "
                "%g; runs of "
                "%.0f s; %d seed(s) per condition and mode (%s); %d noise runs each way. Mean "
                "velocity "
                "v (paper Sec. "
                "III, T = 4 s), cm/s, mean ± sd over seeds. Wall time %.0f s, engine %s with %d "
                "job(s) at once (record %.0f s, runs %.0f s, baselines %.0f s); %d jobs ran, %d "
                "results reused.\n\n",
                p.quick ? " (--quick)" : "", p.record_executions, p.Delta, p.duration, p.seeds,
                seed_range(p).c_str(), p.noise_runs, r.wall_time_s, r.engine.c_str(), r.jobs,
                r.record_wall_s, r.runs_wall_s, r.baselines_wall_s, r.jobs_ran, r.jobs_reused);
  md += buf;
  if (!r.failures.empty()) {
    md += "**" + std::to_string(r.failures.size()) +
          " job(s) left no result**; their runs count as failed below. A restart with the same "
          "--out runs only them.\n\n";
    for (const JobFailure& f : r.failures) {
      md += "- `" + f.id + "`, log `" + f.log.string() + "`:\n\n";
      std::string quoted;
      for (std::size_t b = 0, e; b < f.last_lines.size(); b = e + 1) {
        e = f.last_lines.find('\n', b);
        if (e == std::string::npos) e = f.last_lines.size();
        quoted += "      " + f.last_lines.substr(b, e - b) + "\n";
      }
      md += quoted + "\n";
    }
  }
  if (!r.record_ok) return md + "Recording failed: " + r.record_error + "\n";
  std::snprintf(buf, sizeof buf, "Graph: **%zu nodes, %zu edges** (paper: %d nodes, %d edges).\n\n",
                r.graph_nodes, r.graph_edges, kPaperNodes, kPaperEdges);
  md += buf;
  // The last two columns: the sensory-feedback baseline without a graph (Sec. IV), which the
  // paper does not have, and its ratio to open-loop.
  md +=
      "| condition | open-loop | graph | ratio | paper open-loop | paper graph | paper ratio | "
      "reflex | reflex / open-loop |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < r.conditions.size(); ++i) {
    const ConditionRuns& c = r.conditions[i];
    const PaperReference& ref = paper_references()[i];
    const Stats o = stats_of(c.open_loop, &RunResult::mean_velocity_cm_s);
    const Stats g = stats_of(c.graph, &RunResult::mean_velocity_cm_s);
    const Stats x = stats_of(c.reflex, &RunResult::mean_velocity_cm_s);
    const bool has_reflex = !c.reflex.empty();
    std::snprintf(buf, sizeof buf, "| %s (`%s`) | %s | %s | %s | %.2f | %.2f | %s | %s | %s |\n",
                  c.label.c_str(), c.condition.c_str(), fmt(o).c_str(), fmt(g).c_str(),
                  ratio(o.mean, g.mean).c_str(), ref.open_loop, ref.graph,
                  ratio(ref.open_loop, ref.graph).c_str(), has_reflex ? fmt(x).c_str() : "–",
                  has_reflex ? ratio(o.mean, x.mean).c_str() : "–");
    md += buf;
  }
  {
    const Stats o = stats_of(r.noise.open_loop, &RunResult::mean_velocity_cm_s);
    const Stats g = stats_of(r.noise.graph, &RunResult::mean_velocity_cm_s);
    std::snprintf(
        buf, sizeof buf,
        "| %s (`%s`, %d runs) | %s | %s | %s | %.2f ± %.2f | %.2f ± %.2f | %s | – | – |\n",
        r.noise.label.c_str(), r.noise.condition.c_str(), p.noise_runs, fmt(o).c_str(),
        fmt(g).c_str(), ratio(o.mean, g.mean).c_str(), kPaperNoiseOpenLoop, kPaperNoiseSd,
        kPaperNoiseGraph, kPaperNoiseSd, ratio(kPaperNoiseOpenLoop, kPaperNoiseGraph).c_str());
    md += buf;
  }
  const Stats ro = stats_of(r.conditions[0].open_loop, &RunResult::roll_variance_rad2);
  const Stats rg = stats_of(r.conditions[0].graph, &RunResult::roll_variance_rad2);
  std::snprintf(buf, sizeof buf,
                "\nTorso roll variance in identical conditions: open-loop %s, graph %s rad² "
                "(paper: %.4f, %.4f).\n",
                fmt(ro, 4).c_str(), fmt(rg, 4).c_str(), kPaperRollOpenLoop, kPaperRollGraph);
  md += buf;
  if (r.transition_time_measured)
    std::snprintf(buf, sizeof buf,
                  "Mean state-transition time t_T in graph replay (identical conditions): %.1f ms "
                  "(paper: %.0f ms); the noise experiment's open-loop baseline uses it.\n",
                  1000 * r.transition_time_s, 1000 * kPaperTransitionTime);
  else
    std::snprintf(buf, sizeof buf,
                  "Mean state-transition time t_T: **not measured** (no graph replay in identical "
                  "conditions completed a transition); the noise experiment's open-loop baseline "
                  "uses the paper's %.0f ms instead.\n",
                  1000 * kPaperTransitionTime);
  md += buf;
  md +=
      "\nForward progress (COM displacement along the crawl direction, m) — v is a norm, so "
      "sliding back "
      "counts as speed:\n\n| condition | open-loop | graph |\n|---|---|---|\n";
  append_two_cell_rows(md, r, [](const ConditionRuns& c) {
    return std::pair{fmt(stats_of(c.open_loop, &RunResult::forward_progress_m)),
                     fmt(stats_of(c.graph, &RunResult::forward_progress_m))};
  });

  // Paired by seed: how often the graph beat open-loop, and the two-sided sign test.
  md +=
      "\nGraph against open-loop paired by seed (sign test, two-sided; ties count as not "
      "won):\n\n| condition | graph faster (v) | graph further (forward progress) |\n"
      "|---|---|---|\n";
  append_two_cell_rows(md, r, [](const ConditionRuns& c) {
    return std::pair{sign_test_text(sign_test_of(c, &RunResult::mean_velocity_cm_s)),
                     sign_test_text(sign_test_of(c, &RunResult::forward_progress_m))};
  });

  // Tempo: the graph replay's t* runs faster or slower than the key-frames' clock; open-loop
  // at that tempo is the baseline that tells tempo from correction.
  std::snprintf(buf, sizeof buf,
                "\nTempo of the graph replay in identical conditions (t* advance per second): "
                "%.3f%s. Open-loop at that tempo, beside the graph:\n\n",
                r.graph_tempo, r.graph_tempo_measured ? "" : " (not measured: 1 is used)");
  md += buf;
  md +=
      "| condition | open-loop at the graph's tempo, cm/s | graph / it | forward, m | graph "
      "forward, m |\n|---|---|---|---|---|\n";
  for (const ConditionRuns& c : r.conditions) {
    const Stats t = stats_of(c.open_loop_at_graph_tempo, &RunResult::mean_velocity_cm_s);
    const Stats g = stats_of(c.graph, &RunResult::mean_velocity_cm_s);
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %s | %s |\n", c.label.c_str(), fmt(t).c_str(),
                  ratio(t.mean, g.mean).c_str(),
                  fmt(stats_of(c.open_loop_at_graph_tempo, &RunResult::forward_progress_m)).c_str(),
                  fmt(stats_of(c.graph, &RunResult::forward_progress_m)).c_str());
    md += buf;
  }

  append_reflex_section(md, r);

  // How the replay decided (Sec. II-B's branches) and which channel set the distance to the
  // nearest node, summed over the seeds.
  md +=
      "\nReplay decisions, share of all decisions over the seeds:\n\n| condition | edge | "
      "inside Δ, no later edge | reach | hold | distance set by joints | forces | time | "
      "tempo |\n|---|---|---|---|---|---|---|---|---|\n";
  auto decision_row = [&](const ConditionRuns& c) {
    std::array<double, kDecisionBranchCount> branch{};
    std::array<double, kChannelKindCount> kind{};
    double total = 0, tempo = 0;
    int n = 0;
    for (const RunResult& g : c.graph) {
      if (!g.ok) continue;
      for (std::size_t b = 0; b < kDecisionBranchCount; ++b) {
        branch[b] += static_cast<double>(g.graph.decisions_per_branch[b]);
        total += static_cast<double>(g.graph.decisions_per_branch[b]);
      }
      for (std::size_t k = 0; k < kChannelKindCount; ++k)
        kind[k] += static_cast<double>(g.graph.decisions_per_channel_kind[k]);
      tempo += g.tempo;
      ++n;
    }
    if (!(total > 0)) return;
    const auto pc = [&](double x) { return 100.0 * x / total; };
    std::snprintf(buf, sizeof buf,
                  "| %s | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% | %.0f %% | "
                  "%.2f |\n",
                  c.label.c_str(), pc(branch[0]), pc(branch[1]), pc(branch[2]), pc(branch[3]),
                  pc(kind[0]), pc(kind[1]), pc(kind[2]), tempo / n);
    md += buf;
  };
  for (const ConditionRuns& c : r.conditions) decision_row(c);
  decision_row(r.noise);
  return md;
}

nlohmann::json paper_results_json(const PaperResults& r) {
  nlohmann::json j;
  const PaperProtocol& p = r.protocol;
  j["protocol"] = {{"record_executions", p.record_executions},
                   {"delta", p.Delta},
                   {"duration_s", p.duration},
                   {"seeds", p.seeds},
                   {"first_seed", p.first_seed},
                   {"noise_runs", p.noise_runs},
                   {"quick", p.quick},
                   {"sample_period_s", kSensorSamplePeriod},
                   {"time_step_s", SimConfig{}.dt}};
  // How it ran: everything that may differ between engines and invocations of the same work
  // (with each run's and the recording's own wall time; the rest is the same on every engine).
  nlohmann::json failures = nlohmann::json::array();
  for (const JobFailure& f : r.failures)
    failures.push_back({{"id", f.id}, {"log", f.log.string()}});
  j["execution"] = {
      {"engine", r.engine},
      {"jobs", r.jobs},
      {"jobs_ran", r.jobs_ran},
      {"jobs_reused", r.jobs_reused},
      {"wall_time_s", r.wall_time_s},
      {"stage_wall_time_s",
       {{"record", r.record_wall_s}, {"runs", r.runs_wall_s}, {"baselines", r.baselines_wall_s}}},
      {"failed_jobs", failures}};
  j["record"] = {{"ok", r.record_ok},
                 {"error", r.record_error},
                 {"wall_time_s", r.record_wall_s},
                 {"nodes", r.graph_nodes},
                 {"edges", r.graph_edges},
                 {"pruned_edges", r.pruned ? r.pruned->edge_count() : 0}};
  j["transition_time_s"] = r.transition_time_s;
  j["transition_time_measured"] = r.transition_time_measured;
  j["graph_tempo"] = r.graph_tempo;
  j["graph_tempo_measured"] = r.graph_tempo_measured;
  nlohmann::json conditions = nlohmann::json::array();
  for (size_t i = 0; i < r.conditions.size(); ++i) {
    const ConditionRuns& c = r.conditions[i];
    const PaperReference& ref = paper_references()[i];
    conditions.push_back({{"condition", c.condition},
                          {"label", c.label},
                          {"paper", {{"open_loop_cm_s", ref.open_loop}, {"graph_cm_s", ref.graph}}},
                          {"open_loop", runs_json(c.open_loop)},
                          {"graph", runs_json(c.graph)},
                          {"open_loop_at_graph_tempo", runs_json(c.open_loop_at_graph_tempo)},
                          {"reflex", runs_json(c.reflex)}});
  }
  j["conditions"] = conditions;
  j["noise"] = {{"condition", r.noise.condition},
                {"paper",
                 {{"open_loop_cm_s", kPaperNoiseOpenLoop},
                  {"graph_cm_s", kPaperNoiseGraph},
                  {"sd_cm_s", kPaperNoiseSd}}},
                {"open_loop", runs_json(r.noise.open_loop)},
                {"graph", runs_json(r.noise.graph)}};
  j["paper"] = {{"nodes", kPaperNodes},
                {"edges", kPaperEdges},
                {"roll_variance_open_loop", kPaperRollOpenLoop},
                {"roll_variance_graph", kPaperRollGraph},
                {"transition_time_s", kPaperTransitionTime}};
  return j;
}

}  // namespace sg
