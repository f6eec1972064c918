// A shared library that looks like a plugin by name but exports no entry point.
extern "C" int ggtwin_not_the_entry_point() { return 42; }
