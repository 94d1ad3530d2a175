# formbench::report: `formbench report DIR`, one self-contained HTML page of a result folder (the
# claims, Tables 1 and 2 beside the paper's, the spread over trials, figures, provenance), read
# through the experiment library's readers and drawn as inline SVG (docs/results.md, "report.html").
formbench_library(report
  DEPENDS formbench::experiment formbench::core)
# Page text, not a trial's inner loop: -O1 in RelWithDebInfo, like formbench_experiment.
target_compile_options(formbench_report PRIVATE $<$<CONFIG:RelWithDebInfo>:-O1>)
