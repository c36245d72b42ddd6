#include "controllers/plugins/plugin_registry.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <numbers>
#include <set>
#include <stdexcept>

#include "controllers/avoiders/bug.hpp"
#include "controllers/avoiders/scan_geometry.hpp"
#include "controllers/avoiders/tangent_bug.hpp"
#include "controllers/core/angles.hpp"
#include "controllers/fto/fto_injector.hpp"
#include "controllers/strategy/additional_waypoints.hpp"
#include "controllers/strategy/fto_strategy.hpp"
#include "controllers/strategy/heading_jitter.hpp"
#include "controllers/strategy/random_turnback.hpp"
#include "controllers/strategy/speed_modulation.hpp"

namespace protean::controllers {

namespace {

void register_builtins(PluginRegistry& registry) {
  registry.add_avoider("go_to_goal", "straight at the waypoint, no avoidance",
                       [](const PluginContext& c) { return std::make_unique<GoToGoal>(c.steering); });
  registry.add_avoider("tangent_bug", "TangentBug (Kamon, Rimon, Rivlin 1998), the paper's avoider",
                       [](const PluginContext& c) {
                         return std::make_unique<TangentBug>(c.controller.tangent_bug, c.steering, c.body,
                                                             c.fence ? std::optional(c.workspace) : std::nullopt);
                       });
  registry.add_avoider("bug0", "Bug0: to the goal, follow the boundary while blocked", [](const PluginContext& c) {
    return std::make_unique<BugAvoider>(BugAvoider::Variant::bug0, c.controller.bug, c.steering, c.body);
  });
  registry.add_avoider(
      "bug2", "Bug2: leave the boundary on the m-line, closer to the goal", [](const PluginContext& c) {
        return std::make_unique<BugAvoider>(BugAvoider::Variant::bug2, c.controller.bug, c.steering, c.body);
      });
  const auto make_injector = [](const PluginContext& c) { return make_fto_injector(c, c.fto); };
  registry.add_filter("fto_injector", "the paper's fictive-temporary obstacles, per ray min(real, fictive)",
                      make_injector);
  registry.add_strategy(
      "fto", "the paper's fictive-temporary obstacles (Curiac & Volosencu 2015)",
      [make_injector](const PluginContext& c) { return std::make_unique<FtoStrategy>(make_injector(c)); });
  registry.add_strategy("additional_waypoints", "cat-map extra waypoints along each side (Curiac et al. 2018)",
                        [](const PluginContext& c) {
                          const auto& s = c.strategy;
                          AwgSettings settings{s.awg_spacing_m, s.intensity * s.awg_offset_m, s.awg_budget_pct,
                                               c.workspace, c.controller.tangent_bug.clearance_m + 0.2};
                          return std::make_unique<AdditionalWaypoints>(settings, c.fto.seed_xy, s.awg_reach_m);
                        });
  registry.add_strategy(
      "random_turnback", "turn back at a waypoint with probability p (Agmon et al. 2008)", [](const PluginContext& c) {
        return std::make_unique<RandomTurnback>(std::min(1.0, c.strategy.intensity * c.strategy.turnback_p), c.seed);
      });
  registry.add_strategy(
      "speed_modulation", "cruise speed varied by the cat map within bounds", [](const PluginContext& c) {
        const auto& s = c.strategy;
        return std::make_unique<SpeedModulation>(s.intensity * s.speed_depth, s.speed_hold_range_s, c.fto.seed_xy);
      });
  registry.add_strategy(
      "heading_jitter", "random heading offsets for random times (a control baseline)", [](const PluginContext& c) {
        const auto& s = c.strategy;
        return std::make_unique<HeadingJitter>(deg_to_rad(s.intensity * s.jitter_angle_deg), s.jitter_gap_range_s,
                                               s.jitter_hold_range_s, c.seed, c.workspace);
      });
  registry.add_strategy("none", "the fixed patrol, unperturbed",
                        [](const PluginContext&) { return std::make_unique<Strategy>(); });
}

template <class Map>
std::vector<std::pair<std::string, std::string>> listing(const Map& map) {
  std::vector<std::pair<std::string, std::string>> result;
  for (const auto& [name, entry] : map) result.emplace_back(name, entry.description);
  return result;
}

}  // namespace

std::unique_ptr<FtoInjector> make_fto_injector(const PluginContext& c, const FtoConfig& fto,
                                               std::unique_ptr<FtoSource> source) {
  const double speed = fto.length_speed_mps.value_or(c.controller.cruise_speed_mps);
  const double clearance = c.controller.tangent_bug.clearance_m;
  const DodgeRoom room{c.workspace, clearance};
  if (source) return std::make_unique<FtoInjector>(fto, speed, kCorridorShare * clearance, std::move(source), room);
  return std::make_unique<FtoInjector>(fto, speed, kCorridorShare * clearance, c.seed, room);
}

void PluginRegistry::add_avoider(const std::string& name, const std::string& description, AvoiderFactory factory) {
  const std::lock_guard lock(mutex_);
  avoiders_[name] = {description, std::move(factory)};
}

void PluginRegistry::add_all(const PluginRegistry& other) {
  if (&other == this) return;
  const std::scoped_lock lock(mutex_, other.mutex_);
  for (const auto& [name, entry] : other.avoiders_) avoiders_[name] = entry;
  for (const auto& [name, entry] : other.filters_) filters_[name] = entry;
  for (const auto& [name, entry] : other.strategies_) strategies_[name] = entry;
}

void PluginRegistry::remove_avoider(const std::string& name) {
  const std::lock_guard lock(mutex_);
  avoiders_.erase(name);
}

void PluginRegistry::add_filter(const std::string& name, const std::string& description, FilterFactory factory) {
  const std::lock_guard lock(mutex_);
  filters_[name] = {description, std::move(factory)};
}

template <class Map>
typename Map::mapped_type::FactoryType PluginRegistry::factory_of(const Map& entries, const std::string& name,
                                                                  const char* when_none) const {
  const std::lock_guard lock(mutex_);
  const auto it = entries.find(name);
  if (it == entries.end()) {
    const std::string names = names_of(entries);
    throw std::out_of_range("one of: " + (names.empty() ? std::string(when_none) : names));
  }
  return it->second.factory;  // a copy: it runs outside the lock
}

std::unique_ptr<Avoider> PluginRegistry::make_avoider(const std::string& name, const PluginContext& context) const {
  return factory_of(avoiders_, name, "(no avoiders registered)")(context);
}

std::unique_ptr<SensorFilter> PluginRegistry::make_filter(const std::string& name, const PluginContext& context) const {
  return factory_of(filters_, name, "(no filters registered)")(context);
}

void PluginRegistry::add_strategy(const std::string& name, const std::string& description, StrategyFactory factory) {
  const std::lock_guard lock(mutex_);
  strategies_[name] = {description, std::move(factory)};
}

std::unique_ptr<Strategy> PluginRegistry::make_strategy(const std::string& name, const PluginContext& context) const {
  return factory_of(strategies_, name, "(no strategies registered)")(context);
}

std::vector<std::pair<std::string, std::string>> PluginRegistry::strategies() const {
  const std::lock_guard lock(mutex_);
  return listing(strategies_);
}

std::vector<std::pair<std::string, std::string>> PluginRegistry::avoiders() const {
  const std::lock_guard lock(mutex_);
  return listing(avoiders_);
}
std::vector<std::pair<std::string, std::string>> PluginRegistry::filters() const {
  const std::lock_guard lock(mutex_);
  return listing(filters_);
}

std::string PluginRegistry::avoider_names() const {
  const std::lock_guard lock(mutex_);
  return names_of(avoiders_);
}

template <class Map>
std::string PluginRegistry::names_of(const Map& entries) {
  std::string names;
  for (const auto& [name, entry] : entries) names += (names.empty() ? "" : ", ") + name;
  return names;
}

PluginRegistry& plugin_registry() {
  static PluginRegistry* registry = [] {
    auto* r = new PluginRegistry();  // never destroyed: plugins may register from static objects
    register_builtins(*r);
    return r;
  }();
  return *registry;
}

void load_plugin_library(const std::string& path) {
  PluginRegistry& registry = plugin_registry();  // built-ins first, so a plugin may replace one deliberately
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) throw PluginError(path, "no such file");
  if (!std::filesystem::is_regular_file(status)) throw PluginError(path, "not a file");
  // Once per file (by its canonical path): a second load would register it twice.
  static std::mutex loaded_mutex;
  static std::set<std::string> loaded;
  const std::string key = std::filesystem::weakly_canonical(path, error).string();
  const std::lock_guard lock(loaded_mutex);
  if (loaded.count(key) != 0) return;
  void* const handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw PluginError(path, std::string("not a loadable shared library (") + (why ? why : "dlopen failed") + ")");
  }
  // From here on the library stays loaded whatever happens: its static objects may have
  // been handed to the process, and unloading code that may still be referenced is worse.
  using VersionFunction = const char* (*)();
  using RegisterFunction = void (*)(PluginRegistry*);
  const auto version = reinterpret_cast<VersionFunction>(dlsym(handle, "protean_plugin_version"));
  const auto register_all = reinterpret_cast<RegisterFunction>(dlsym(handle, "protean_plugin_register"));
  if (version == nullptr || register_all == nullptr) {
    throw PluginError(path, std::string("not a protean plugin: it has no ") +
                                (version == nullptr ? "protean_plugin_version" : "protean_plugin_register") +
                                " symbol (write PROTEAN_PLUGIN_LIBRARY() once in one of its source files)");
  }
  const std::string built_for = version();
  if (built_for != PROTEAN_VERSION_STRING) {
    throw PluginError(path, "built against protean " + built_for +
                                ", and this is protean " PROTEAN_VERSION_STRING
                                ": build it again against this one (find_package(protean " PROTEAN_VERSION_STRING
                                " EXACT CONFIG))");
  }
  PluginRegistry staged;  // taken whole, or not at all
  try {
    register_all(&staged);
  } catch (const std::exception& e) {
    throw PluginError(path, std::string("its registration threw: ") + e.what());
  } catch (...) {
    throw PluginError(path, "its registration threw something that is not a std::exception");
  }
  registry.add_all(staged);
  loaded.insert(key);
}

}  // namespace protean::controllers
