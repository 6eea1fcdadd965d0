// A shared object with no Qt plugin entry point (no Q_PLUGIN_METADATA): what a
// library built as a plain .so, or the wrong file in a plugin folder, looks like. The
// loader must refuse it in one line naming the file.
extern "C" int kinegraph_test_not_a_plugin() { return 42; }
