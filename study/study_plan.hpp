// What `springbok study` runs: the scenes, sweeps and durations of each part,
// full (for docs/ACCURACY.md, a few minutes on 2 cores) or quick (seconds,
// for tests: the same code on small sweeps, not for conclusions).
#pragma once

#include <vector>

#include "body/fitness.hpp"
#include "core/model_spec.hpp"
#include "study/fitness_fidelity.hpp"
#include "study/stability_study.hpp"
#include "study/study_report.hpp"
#include "study/study_scenes.hpp"
#include "study/work_precision.hpp"

namespace springbok::study {

struct StudyPlan {
  std::vector<StudyScene> work_scenes;
  WorkPrecisionConfig work;
  std::vector<StudyScene> stability_scenes;
  StabilityConfig stability;
  std::vector<Integrator> stability_methods;
  FidelityConfig fidelity;   // its fitness and baseline dt come from the gait config
};

StudyPlan full_plan(const ModelSpec& walker);
StudyPlan quick_plan(const ModelSpec& walker);
FitnessConfig quick_fitness();

// Every (scene, method) of the plan's stability part, with the theory beside it.
std::vector<StabilityEntry> run_stability(const StudyPlan& plan);

}  // namespace springbok::study
