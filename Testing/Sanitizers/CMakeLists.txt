# Canaries of the sanitizer build (EBR_SANITIZE=ON only): each test passes if and only if the
# sanitizer reports the planted bug, so a sanitizer run cannot pass because a check was off.
add_executable(SanitizerCanary SanitizerCanary.cxx)
foreach(mode_report IN ITEMS "leak|LeakSanitizer: detected memory leaks"
    "overflow|AddressSanitizer: heap-buffer-overflow" "undefined|runtime error: signed integer overflow")
  string(REPLACE "|" ";" pair "${mode_report}")
  list(GET pair 0 mode)
  list(GET pair 1 report)
  add_test(NAME sanitizer.canary.${mode} COMMAND SanitizerCanary ${mode})
  set_tests_properties(sanitizer.canary.${mode} PROPERTIES LABELS "sanitizer"
    PASS_REGULAR_EXPRESSION "${report}" TIMEOUT 60)
endforeach()
ebr_scale_test_timeouts()
