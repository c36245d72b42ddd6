#pragma once
// The controllers' composition root: avoiders, sensor filters and strategies created by
// name, above everything it composes (core, avoiders, fto, mission, strategy). Built-ins
// are registered explicitly (so no linker can drop them). An external shared library adds
// its own with one macro each, names itself a plugin once, and is loaded with
// `protean run --plugin path.so` or a scenario's `plugins:` list (docs/controllers.md, Plugins):
//
//   class Spinner : public protean::controllers::Avoider {
//    public:
//     explicit Spinner(const protean::controllers::PluginContext& context);
//     ...
//   };
//   PROTEAN_REGISTER_AVOIDER(Spinner, "spinner", "turns in place forever");
//   PROTEAN_PLUGIN_LIBRARY()  // once per library, in one of its source files
//
// Loading a library registers nothing by itself: protean first checks the protean version
// it was built against (protean_plugin_version), then calls its protean_plugin_register
// with a registry of its own, and takes the entries only if that returned.

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/avoiders/go_to_goal.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/body_footprint.hpp"
#include "controllers/core/controller_config.hpp"
#include "controllers/core/sensor_filter.hpp"
#include "controllers/fto/fto_config.hpp"
#include "controllers/fto/fto_injector.hpp"
#include "controllers/mission/workspace.hpp"
#include "controllers/strategy/strategy.hpp"
#include "controllers/strategy/strategy_config.hpp"
#include "protean/version.hpp"

namespace protean::controllers {

/// What a plugin is built from: the scenario's controller, FTO and strategy settings, the
/// robot's footprint and the workspace its mission keeps inside.
struct PluginContext {
  const ControllerConfig& controller;
  const FtoConfig& fto;
  const StrategyConfig& strategy;
  GoToGoalConfig steering;  ///< the speed and turn limits in force
  std::uint64_t seed = 1;
  BodyFootprint body;   ///< the robot's plan view (from its collision shapes)
  Workspace workspace;  ///< the border the robot's footprint never crosses
  bool fence = true;    ///< the avoider knows the border (workspace.fence)
};

/// protean's FTO injector for `fto` as the fto strategy builds it: v in l = 2 v t_a from
/// fto.length_speed_mps or the cruise speed, "in the way" within the avoiders' corridor,
/// the dodges inside the workspace, passing ends at TangentBug's clearance. Its FTO times
/// come from `source` when one is given (a plugin's own), else from fto.source.
std::unique_ptr<FtoInjector> make_fto_injector(const PluginContext& context, const FtoConfig& fto,
                                               std::unique_ptr<FtoSource> source = nullptr);

using AvoiderFactory = std::function<std::unique_ptr<Avoider>(const PluginContext&)>;
using FilterFactory = std::function<std::unique_ptr<SensorFilter>(const PluginContext&)>;
using StrategyFactory = std::function<std::unique_ptr<Strategy>(const PluginContext&)>;

class PluginRegistry {
 public:
  void add_avoider(const std::string& name, const std::string& description, AvoiderFactory factory);
  /// Takes an avoider out again (the Python module's per-run avoiders).
  void remove_avoider(const std::string& name);
  void add_filter(const std::string& name, const std::string& description, FilterFactory factory);
  void add_strategy(const std::string& name, const std::string& description, StrategyFactory factory);

  /// Throws std::out_of_range naming the registered choices when `name` is unknown.
  std::unique_ptr<Avoider> make_avoider(const std::string& name, const PluginContext& context) const;
  std::unique_ptr<SensorFilter> make_filter(const std::string& name, const PluginContext& context) const;
  std::unique_ptr<Strategy> make_strategy(const std::string& name, const PluginContext& context) const;

  /// (name, description) pairs, sorted by name.
  std::vector<std::pair<std::string, std::string>> avoiders() const;
  std::vector<std::pair<std::string, std::string>> filters() const;
  std::vector<std::pair<std::string, std::string>> strategies() const;
  std::string avoider_names() const;  ///< "bug0, bug2, ..." for messages

  /// Takes every entry of `other`, replacing those of the same names.
  void add_all(const PluginRegistry& other);

 private:
  template <class Factory>
  struct Entry {
    using FactoryType = Factory;
    std::string description;
    Factory factory;
  };
  template <class Map>
  static std::string names_of(const Map& entries);
  /// The factory registered as `name` (std::out_of_range naming the choices if none).
  template <class Map>
  typename Map::mapped_type::FactoryType factory_of(const Map& entries, const std::string& name,
                                                    const char* when_none) const;

  mutable std::mutex mutex_;  ///< runs in threads (the Python module) build avoiders while others register
  std::map<std::string, Entry<AvoiderFactory>> avoiders_;
  std::map<std::string, Entry<FilterFactory>> filters_;
  std::map<std::string, Entry<StrategyFactory>> strategies_;
};

/// The process's registry, with the built-in avoiders in it.
PluginRegistry& plugin_registry();

/// Why a plugin library was refused: `what()` is "FILE: REASON".
class PluginError : public std::runtime_error {
 public:
  PluginError(const std::string& file, const std::string& reason)
      : std::runtime_error(file + ": " + reason), file_(file), reason_(reason) {}
  const std::string& file() const { return file_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_, reason_;
};

/// Loads a plugin library into the process's registry: dlopen, the version check, then its
/// registrations. Throws PluginError, with nothing registered, for a file that is missing,
/// not a shared library, not a protean plugin, built against another protean version, or
/// whose registration throws. Loading the same file again does nothing.
void load_plugin_library(const std::string& path);

namespace plugin_detail {

using Registration = void (*)(PluginRegistry&);

/// This shared object's registrations, waiting for protean_plugin_register. Hidden, so
/// each library (and the program) has a list of its own.
[[gnu::visibility("hidden")]] inline std::vector<Registration>& pending() {
  static std::vector<Registration> registrations;
  return registrations;
}
[[gnu::visibility("hidden")]] inline bool defer(Registration registration) {
  pending().push_back(registration);
  return true;
}
[[gnu::visibility("hidden")]] inline void register_pending(PluginRegistry& registry) {
  for (const Registration registration : pending()) registration(registry);
}

}  // namespace plugin_detail

}  // namespace protean::controllers

#define PROTEAN_PLUGIN_CONCAT_(a, b) a##b
#define PROTEAN_PLUGIN_CONCAT(a, b) PROTEAN_PLUGIN_CONCAT_(a, b)

/// Registers class `Type` (constructible from a PluginContext, derived from `Base`) with
/// the registry's `add`: what the three macros below share.
#define PROTEAN_REGISTER_AS_(add, Base, Type, name, description)                                          \
  static const bool PROTEAN_PLUGIN_CONCAT(protean_registered_, __LINE__) =                                \
      ::protean::controllers::plugin_detail::defer([](::protean::controllers::PluginRegistry& registry) { \
        registry.add(name, description,                                                                   \
                     [](const ::protean::controllers::PluginContext& context) -> std::unique_ptr<Base> {  \
                       return std::make_unique<Type>(context);                                            \
                     });                                                                                  \
      })

/// Registers avoider class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_AVOIDER(Type, name, description) \
  PROTEAN_REGISTER_AS_(add_avoider, ::protean::controllers::Avoider, Type, name, description)
/// Registers sensor-filter class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_FILTER(Type, name, description) \
  PROTEAN_REGISTER_AS_(add_filter, ::protean::controllers::SensorFilter, Type, name, description)
/// Registers strategy class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_STRATEGY(Type, name, description) \
  PROTEAN_REGISTER_AS_(add_strategy, ::protean::controllers::Strategy, Type, name, description)

/// Makes a shared library a protean plugin: write it once, in one of its source files. It
/// defines the two symbols protean looks up when it loads the library: the protean version
/// the library was built against, and the function that registers its avoiders, filters
/// and strategies.
#define PROTEAN_PLUGIN_LIBRARY()                                                                                    \
  extern "C" [[gnu::visibility("default")]] const char* protean_plugin_version() { return PROTEAN_VERSION_STRING; } \
  extern "C" [[gnu::visibility("default")]] void protean_plugin_register(                                           \
      ::protean::controllers::PluginRegistry* registry) {                                                           \
    ::protean::controllers::plugin_detail::register_pending(*registry);                                             \
  }
