// LeakSanitizer suppressions for the sim tests (only compiled into effect
// under AddressSanitizer: CI's HOROPTER_SANITIZE build).
//
// Mesa's OSMesa keeps the framebuffer objects that OSMesaMakeCurrent
// allocates (struct osmesa_buffer and its renderbuffers) in a global list that
// OSMesaDestroyContext does not free, and the OSMesa API has no call that
// frees them; LeakSanitizer reports them at exit (a few kB per Renderer, all
// allocated inside libOSMesa). The suppression below matches only leaks whose
// allocation stack contains a frame of libOSMesa, so a leak in Horopter's own
// code (whose stack never passes through libOSMesa: OSMesa calls no callback
// of ours) is still reported.
//
// The runtime calls __lsan_default_suppressions() at start-up when the
// program defines it (sanitizer_common's documented hook); it is used instead
// of LSAN_OPTIONS=suppressions=... because gtest_discover_tests creates the
// CTest tests at test time, so their ENVIRONMENT cannot be set by name here.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif
