// A shared library that is not a protean plugin: it has no protean_plugin_* symbols.
extern "C" [[gnu::visibility("default")]] int protean_test_answer() { return 42; }
