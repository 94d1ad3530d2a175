# lib/bench: unit tests of the measuring helpers (nothing here is timed; the benchmark itself is
# `formbench bench`, kept out of CTest) and the per-step allocation check.
formbench_add_test(bench_test SOURCES bench_helpers_test.cpp targets_test.cpp
                   LIBS formbench::bench)
# The allocation check replaces malloc in its executable (formbench::allocation_hooks), which
# the sanitizers also do: it only exists in builds without them, as an executable of its own.
if(NOT FORMBENCH_SANITIZE)
  formbench_add_test(bench_alloc_test STANDALONE SOURCES step_allocations_test.cpp
                     LIBS formbench::bench formbench::allocation_hooks)
endif()
