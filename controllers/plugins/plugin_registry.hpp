#pragma once
// The controllers' composition root: avoiders, sensor filters and strategies created by
// name, above everything it composes (core, avoiders, fto, mission, strategy). Built-ins
// are registered explicitly (so no linker can drop them); an external shared library adds
// its own with one macro and is loaded with `protean run --plugin path.so`:
//
//   class Spinner : public protean::controllers::Avoider {
//    public:
//     explicit Spinner(const protean::controllers::PluginContext& context);
//     ...
//   };
//   PROTEAN_REGISTER_AVOIDER(Spinner, "spinner", "turns in place forever");

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "controllers/avoiders/go_to_goal.hpp"
#include "controllers/core/avoider.hpp"
#include "controllers/core/body_footprint.hpp"
#include "controllers/core/controller_config.hpp"
#include "controllers/core/sensor_filter.hpp"
#include "controllers/fto/fto_config.hpp"
#include "controllers/mission/workspace.hpp"
#include "controllers/strategy/strategy.hpp"
#include "controllers/strategy/strategy_config.hpp"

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

/// dlopens a plugin library, whose static registrations then run. Throws
/// std::runtime_error with the loader's message.
void load_plugin_library(const std::string& path);

}  // namespace protean::controllers

#define PROTEAN_PLUGIN_CONCAT_(a, b) a##b
#define PROTEAN_PLUGIN_CONCAT(a, b) PROTEAN_PLUGIN_CONCAT_(a, b)

/// Registers avoider class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_AVOIDER(Type, name, description)                                                        \
  static const bool PROTEAN_PLUGIN_CONCAT(protean_registered_avoider_, __LINE__) =                               \
      (::protean::controllers::plugin_registry().add_avoider(                                                    \
           name, description,                                                                                    \
           [](const ::protean::controllers::PluginContext& context)                                              \
               -> std::unique_ptr<::protean::controllers::Avoider> { return std::make_unique<Type>(context); }), \
       true)

/// Registers sensor-filter class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_FILTER(Type, name, description)                                                              \
  static const bool PROTEAN_PLUGIN_CONCAT(protean_registered_filter_, __LINE__) =                                     \
      (::protean::controllers::plugin_registry().add_filter(                                                          \
           name, description,                                                                                         \
           [](const ::protean::controllers::PluginContext& context)                                                   \
               -> std::unique_ptr<::protean::controllers::SensorFilter> { return std::make_unique<Type>(context); }), \
       true)

/// Registers strategy class `Type` (constructible from a PluginContext) as `name`.
#define PROTEAN_REGISTER_STRATEGY(Type, name, description)                                                        \
  static const bool PROTEAN_PLUGIN_CONCAT(protean_registered_strategy_, __LINE__) =                               \
      (::protean::controllers::plugin_registry().add_strategy(                                                    \
           name, description,                                                                                     \
           [](const ::protean::controllers::PluginContext& context)                                               \
               -> std::unique_ptr<::protean::controllers::Strategy> { return std::make_unique<Type>(context); }), \
       true)
