#pragma once
// The named faults (docs/grading.md, "Named faults"): the mistakes students
// make in this assignment, each modelled as an alternative of the CPU twins
// (cpu::TwinFault, one term or input replaced), named as a TA would say it.
// A scene that fails its golden and every accepted variant is compared with
// the golden of each of its task's faults; a match names the fault and the
// task is charged the fault's rubric deduction instead of a severity.
#include <string>
#include <vector>

#include "cpu/twins/twin.h"
#include "scene/scene.h"

namespace sheen {

struct FaultModel {
  cpu::TwinFault fault;
  const char* name;       // what the student did, in a TA's words
  bool in_torus_vert;     // charged as the submission's torus.vert fault
  unsigned tasks;         // bit t: task t's picture shows it
};

// Every modelled fault, in the order the grader tries them.
const std::vector<FaultModel>& fault_models();
// Those whose picture task N shows.
std::vector<const FaultModel*> task_faults(int task);
// The model of a rubric key (cpu::twin_fault_key); null if none.
const FaultModel* fault_model(const std::string& key);

// The scene a fault's golden renders: the inputs a fault of the scene's
// inputs (no ambient, hard-coded radii) overrides, else the scene itself.
Scene faulted_scene(const Scene& scene, cpu::TwinFault fault);

}  // namespace sheen
