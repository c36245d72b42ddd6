# An out-of-tree protean plugin: an avoider, an FTO source and a strategy in one shared
# library, built against an installed protean (docs/controllers.md, Plugins):
#   cmake -S examples/plugin -B build-plugin -DCMAKE_PREFIX_PATH=P && cmake --build build-plugin
#   P/bin/protean run paper_empty --plugin build-plugin/libexample_plugin.so \
#       --set controller.avoider=example_cautious --set strategy.name=none
cmake_minimum_required(VERSION 3.25)
project(protean_example_plugin LANGUAGES CXX)

# A plugin fits only the protean version it was built against: protean refuses others.
find_package(protean CONFIG REQUIRED)

add_library(example_plugin MODULE cautious_avoider.cpp metronome_source.cpp speed_wave_strategy.cpp plugin.cpp)
# protean::plugin is headers only: the plugin's calls into protean resolve against the
# program that loads it.
target_link_libraries(example_plugin PRIVATE protean::plugin)
