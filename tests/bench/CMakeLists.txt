# lib/bench: unit tests of the measuring helpers (nothing here is timed; the benchmark itself is
# `formbench bench`, kept out of CTest) and the per-step allocation check.
formbench_add_test(bench_test SOURCES bench_helpers_test.cpp targets_test.cpp
                   LIBS formbench::bench)
# The allocation check needs the counting allocator (formbench::allocation_hooks), which
# replaces malloc as the sanitizers also do: it only exists in builds without them.
if(NOT FORMBENCH_SANITIZE)
  formbench_add_test(bench_alloc_test SOURCES step_allocations_test.cpp
                     LIBS formbench::bench formbench::allocation_hooks)
endif()
