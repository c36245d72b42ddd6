// protean agmon --d D --t T --tau TAU [--p P]: Agmon's abstract perimeter-patrol model
// (controllers/team/agmon_model.hpp). Prints the probability of penetration detection of
// every segment between two robots, the optimal p and its min PPD; --json for scripts,
// --plot for min PPD against p.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "controllers/team/agmon_model.hpp"
#include "render/xy_chart.hpp"
#include "tools/protean/commands.hpp"

namespace protean::tools {

namespace {

using controllers::team::AgmonPatrol;

struct AgmonOptions {
  AgmonPatrol model;
  std::optional<double> p;
  bool json = false;
  std::string plot;
};

std::size_t weakest(const std::vector<double>& ppd) {
  return static_cast<std::size_t>(std::min_element(ppd.begin(), ppd.end()) - ppd.begin());
}

void print_text(const AgmonOptions& o, const controllers::team::AgmonOptimum& best, const std::vector<double>& ppd,
                double p) {
  std::printf("Agmon's perimeter patrol model: d = %d (segments), t = %d and tau = %d (steps)\n", o.model.d_segments,
              o.model.t_steps, o.model.tau_steps);
  std::printf("  %-18s %8s %9s %16s\n", "", "p", "min PPD", "weakest segment");
  if (o.p) std::printf("  %-18s %8.4f %9.6f %16zu\n", "given", p, ppd[weakest(ppd)], weakest(ppd) + 1);
  const auto at_best = controllers::team::penetration_detection(o.model, best.p);
  std::printf("  %-18s %8.4f %9.6f %16zu\n", "optimal (p*)", best.p, best.min_ppd, weakest(at_best) + 1);
  std::printf("PPD of each segment at p = %.4f%s:\n", p, o.p ? "" : " (p*)");
  std::printf("  %7s %9s\n", "segment", "PPD");
  for (std::size_t i = 0; i < ppd.size(); ++i) std::printf("  %7zu %9.6f\n", i + 1, ppd[i]);
}

void print_json(const AgmonOptions& o, const controllers::team::AgmonOptimum& best, const std::vector<double>& ppd,
                double p) {
  const nlohmann::json out{{"d_segments", o.model.d_segments},
                           {"t_steps", o.model.t_steps},
                           {"tau_steps", o.model.tau_steps},
                           {"p", p},
                           {"ppd", ppd},
                           {"min_ppd", ppd[weakest(ppd)]},
                           {"p_optimal", best.p},
                           {"min_ppd_optimal", best.min_ppd}};
  std::printf("%s\n", out.dump(2).c_str());
}

void write_plot(const AgmonOptions& o, const controllers::team::AgmonOptimum& best) {
  render::ChartSeries curve{"min PPD over the segments", {}, {}};
  for (int g = 0; g <= 200; ++g) {
    const double p = g / 200.0;
    curve.points.emplace_back(p, controllers::team::min_penetration_detection(o.model, p));
  }
  char label[64];
  std::snprintf(label, sizeof label, "p* = %.3f", best.p);
  const render::ChartSeries optimum{"optimum", {{best.p, best.min_ppd}}, {label}};
  char title[128];
  std::snprintf(title, sizeof title, "Agmon's model: d = %d, t = %d, tau = %d", o.model.d_segments, o.model.t_steps,
                o.model.tau_steps);
  render::write_png(o.plot, render::plot_chart({title, "p (probability of going on)", "min PPD", {curve, optimum}}));
}

}  // namespace

Command add_agmon_command(CLI::App& app) {
  auto options = std::make_shared<AgmonOptions>();
  CLI::App* sub = app.add_subcommand(
      "agmon", "Agmon's abstract perimeter-patrol model: each segment's probability of penetration detection, and p*");
  sub->add_option("--d", options->model.d_segments, "segments between consecutive robots")->required();
  sub->add_option("--t", options->model.t_steps, "steps the intruder needs to penetrate")->required();
  sub->add_option("--tau", options->model.tau_steps, "steps a turn takes (this one included)")->required();
  sub->add_option("--p", options->p, "probability of going on (default: print the PPDs at p*)");
  sub->add_flag("--json", options->json, "print JSON instead of tables");
  sub->add_option("--plot", options->plot, "write min PPD against p as a PNG");
  return {sub, [options]() {
            const AgmonOptions& o = *options;
            try {
              controllers::team::validate(o.model);
              if (o.p && !(*o.p >= 0.0 && *o.p <= 1.0)) throw std::invalid_argument("--p must be in [0, 1]");
            } catch (const std::invalid_argument& e) {
              std::fprintf(stderr, "protean agmon: %s\n", e.what());
              return static_cast<int>(kExitBadInput);
            }
            const auto best = controllers::team::optimal_p(o.model);
            const double p = o.p.value_or(best.p);
            const auto ppd = controllers::team::penetration_detection(o.model, p);
            if (!o.plot.empty()) {
              try {
                write_plot(o, best);
              } catch (const std::runtime_error& e) {
                std::fprintf(stderr, "protean agmon: %s\n", e.what());
                return static_cast<int>(kExitBadInput);
              }
            }
            if (o.json) {
              print_json(o, best, ppd, p);
            } else {
              print_text(o, best, ppd, p);
            }
            return static_cast<int>(kExitOk);
          }};
}

}  // namespace protean::tools
