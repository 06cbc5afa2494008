// How much memory a run may take on this machine: what the kernel says is
// available, within the cgroup's limit when the job has one (Slurm, a
// container). Scenes too large for it are refused before they are built.
#pragma once

namespace springbok {

// Bytes; 0 when this system does not say.
double memory_available();

}  // namespace springbok
