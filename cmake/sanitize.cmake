# VIBRO_SANITIZE=ON: AddressSanitizer + UndefinedBehaviorSanitizer for every vibro target (the
# libraries, the executable and the tests all link vibro_flags). Undefined behaviour aborts
# instead of printing and going on, so a test sees it. Use a separate build directory, e.g.
#   cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVIBRO_SANITIZE=ON
# (docs/robustness.md). Interface properties are resolved at generation time, so setting them
# here (after src/ is added) still reaches the targets defined there.
option(VIBRO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(VIBRO_SANITIZE)
  set(vibro_sanitize_flags -fsanitize=address,undefined -fno-sanitize-recover=undefined
                           -fno-omit-frame-pointer)
  target_compile_options(vibro_flags INTERFACE ${vibro_sanitize_flags})
  target_link_options(vibro_flags INTERFACE ${vibro_sanitize_flags})
  message(STATUS "vibro: building with AddressSanitizer and UndefinedBehaviorSanitizer")
endif()
