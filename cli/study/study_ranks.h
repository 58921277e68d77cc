// The processes of a study: one, or the ranks of an MPI launch (`mpirun -np P porebed study ...`).
// Beds are dealt out by rank (bed i to rank i mod P), each bed written by its one rank; rank 0
// merges the results once every rank is done.
//
// MPI is initialised only when the process was started by an MPI launcher (Open MPI's
// OMPI_COMM_WORLD_*, PMIx's PMIX_RANK, MPICH/PMI's PMI_SIZE / PMI_RANK): a plain `porebed study`
// never calls MPI_Init, not even in a PB_WITH_MPI build. Only the thread that constructed the
// Ranks may call its members (MPI_THREAD_FUNNELED). MPI errors never abort the process: they are
// thrown as std::runtime_error naming the call and Open MPI's message.
#pragma once

namespace pb::cli {

class Ranks {
 public:
  // Initialises MPI when this process was started by an MPI launcher and porebed was built with
  // PB_WITH_MPI; a single rank otherwise. Throws std::runtime_error when launched by MPI with
  // several ranks but built without MPI (the ranks would all run every bed), or when MPI fails
  // to start.
  static Ranks from_environment();
  Ranks(const Ranks&) = delete;
  Ranks& operator=(const Ranks&) = delete;
  Ranks(Ranks&& other) noexcept;
  // Finalizes MPI once every rank has come here (an exit barrier on a private communicator).
  // A rank that leaves early - unwound by an exception, or without ever calling all_done - waits
  // for the others at most a few seconds: if they do not come (they are still running beds, or
  // waiting in all_done for this rank), MPI_Finalize would hang every rank, so this rank leaves
  // MPI unfinalized and the launcher, seeing a rank end without MPI_Finalize, ends the job.
  ~Ranks();

  int rank() const { return rank_; }
  int size() const { return size_; }
  // True when MPI was initialised (a launcher started this process and porebed has MPI).
  bool mpi() const { return mpi_; }
  // Waits for every rank; returns true if any rank passed `failed` = true. Throws
  // std::runtime_error when the MPI reduction fails.
  bool all_done(bool failed);

 private:
  Ranks(int rank, int size, bool mpi) : rank_(rank), size_(size), mpi_(mpi) {}
  int rank_ = 0, size_ = 1;
  bool mpi_ = false;     // this object owns an initialised MPI (finalized by the destructor)
  bool synced_ = false;  // all_done has completed at least once
  int exit_comm_ = -1;   // the exit barrier's communicator as MPI_Comm_c2f (keeps mpi.h out
                         // of this header); -1 when there is none
};

}  // namespace pb::cli
