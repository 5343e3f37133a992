// common/leak_suppressions.cpp — LeakSanitizer's suppressions, for libraries that keep an allocation for the
// life of the process. A program has one such hook, and a member of a static library is linked only when
// something references it, so this unit is linked as an object into every program (rodforge, the test
// programs); it is empty in builds without AddressSanitizer.
#if defined(__SANITIZE_ADDRESS__)
// OpenCASCADE allocates its STEP reader tables once per process and never frees them (about 3 KB, the same for
// one file or a hundred); fontconfig keeps its font configuration once librsvg has laid out the text of a PNG
// plot (exporter/png_module.cpp).
extern "C" const char* __lsan_default_suppressions() { return "leak:libTK\nleak:libfontconfig.so\n"; }
#endif
