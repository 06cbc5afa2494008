# The accuracy study: work-precision, stability, fitness fidelity and the
# champion audit. Plain C++ over springbok_core and springbok_body; the
# CLI writes its tables and runs plot_study.py for the charts.
add_library(springbok_study
  statistics.cpp
  time_step.cpp
  study_scenes.cpp
  work_precision.cpp
  stability_study.cpp
  fitness_fidelity.cpp
  audit.cpp
  csv_table.cpp
  study_report.cpp
  study_plan.cpp
)
target_include_directories(springbok_study PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(springbok_study PUBLIC springbok_core springbok_body)
