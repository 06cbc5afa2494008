// MPI for the length of a command: initialised only when the process was
// started by an MPI launcher (mpirun, srun), so a plain `springbok evolve`
// runs without MPI at all.
#pragma once

#include <string>

namespace springbok::mpi {

// True when the environment says an MPI launcher started this process.
bool launched_by_mpi();

class Session {
 public:
  Session();   // MPI_Init_thread, funneled: OpenMP threads never call MPI
  ~Session();  // MPI_Finalize
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  std::string host() const;

  // Ends every rank of the job: for an error after which waiting for the
  // others could hang.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

}  // namespace springbok::mpi
