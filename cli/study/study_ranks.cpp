#include "study_ranks.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>

#ifdef PB_WITH_MPI
#include <mpi.h>
#endif

namespace pb::cli {

namespace {

// The value of an environment variable as a non-negative integer; -1 when unset or not a number.
int env_int(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return -1;
  char* end = nullptr;
  const long n = std::strtol(value, &end, 10);
  if (*end != '\0' || n < 0 || n > (1L << 30)) return -1;
  return static_cast<int>(n);
}

// What the launcher told this process, before any MPI call.
struct Launch {
  bool launched = false;  // started by mpirun / mpiexec / srun (PMI or PMIx)
  int size = -1;          // -1 when the launcher does not say
  int rank = -1;
  std::string by;         // the variable that told us, for messages
};

Launch launch_from_environment() {
  Launch l;
  // Open MPI's mpirun (OMPI_COMM_WORLD_*), PMIx launchers (PMIX_RANK: Open MPI >= 2,
  // srun --mpi=pmix), MPICH's Hydra and srun --mpi=pmi2 (PMI_SIZE, PMI_RANK).
  const struct { const char* size; const char* rank; } vars[] = {
      {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK"},
      {nullptr, "PMIX_RANK"},
      {"PMI_SIZE", "PMI_RANK"},
  };
  for (const auto& v : vars) {
    const int size = v.size != nullptr ? env_int(v.size) : -1;
    const int rank = env_int(v.rank);
    if (size < 0 && rank < 0) continue;
    if (!l.launched) l.by = size >= 0 ? v.size : v.rank;
    l.launched = true;
    if (l.size < 0) l.size = size;
    if (l.rank < 0) l.rank = rank;
  }
  return l;
}

#ifdef PB_WITH_MPI
[[noreturn]] void throw_mpi(const char* call, int code) {
  char text[MPI_MAX_ERROR_STRING] = {0};
  int length = 0;
  std::string message = "porebed study: " + std::string(call) + " failed";
  if (MPI_Error_string(code, text, &length) == MPI_SUCCESS && length > 0)
    message += ": " + std::string(text, static_cast<std::size_t>(length));
  else
    message += " (MPI error " + std::to_string(code) + ")";
  throw std::runtime_error(message);
}

void check_mpi(const char* call, int code) {
  if (code != MPI_SUCCESS) throw_mpi(call, code);
}

// How long a rank that leaves early waits for the others in the exit barrier.
constexpr std::chrono::seconds early_exit_wait{5};
#endif

}  // namespace

Ranks Ranks::from_environment() {
  const Launch l = launch_from_environment();
  if (!l.launched) return Ranks(0, 1, false);  // a plain run: never MPI_Init (singleton init)
#ifdef PB_WITH_MPI
  int initialized = 0;
  check_mpi("MPI_Initialized", MPI_Initialized(&initialized));
  if (initialized != 0)
    throw std::runtime_error("porebed study: MPI is already initialised in this process");
  int provided = MPI_THREAD_SINGLE;
  // A failing MPI_Init_thread falls under MPI_ERRORS_ARE_FATAL (there is no communicator yet to
  // set a handler on): Open MPI aborts there when its launcher environment is broken.
  check_mpi("MPI_Init_thread", MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided));
  // A provided level below FUNNELED is accepted: only the main thread ever calls MPI.
  Ranks ranks(0, 1, true);  // owns MPI now: the destructor finalizes if anything below throws
  // From here on MPI errors are returned, checked and thrown, never fatal.
  check_mpi("MPI_Comm_set_errhandler", MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN));
  int rank = 0, size = 1;
  check_mpi("MPI_Comm_rank", MPI_Comm_rank(MPI_COMM_WORLD, &rank));
  check_mpi("MPI_Comm_size", MPI_Comm_size(MPI_COMM_WORLD, &size));
  // The exit barrier gets its own communicator, so that it can never match an all_done.
  MPI_Comm exit_comm = MPI_COMM_NULL;
  check_mpi("MPI_Comm_dup", MPI_Comm_dup(MPI_COMM_WORLD, &exit_comm));
  ranks.exit_comm_ = static_cast<int>(MPI_Comm_c2f(exit_comm));
  check_mpi("MPI_Comm_set_errhandler", MPI_Comm_set_errhandler(exit_comm, MPI_ERRORS_RETURN));
  ranks.rank_ = rank;
  ranks.size_ = size;
  return ranks;
#else
  if (l.size > 1 || l.rank > 0)
    throw std::runtime_error(
        "porebed study was started by an MPI launcher (" + l.by + ") with " +
        (l.size > 1 ? std::to_string(l.size) : std::string("several")) +
        " ranks, but this porebed was built without MPI (configure with -DPB_WITH_MPI=ON); "
        "every rank would run every bed");
  return Ranks(0, 1, false);
#endif
}

Ranks::Ranks(Ranks&& other) noexcept
    : rank_(other.rank_), size_(other.size_), mpi_(other.mpi_), synced_(other.synced_),
      exit_comm_(other.exit_comm_) {
  other.mpi_ = false;
}

Ranks::~Ranks() {
#ifdef PB_WITH_MPI
  if (!mpi_) return;
  int finalized = 0;
  if (MPI_Finalized(&finalized) != MPI_SUCCESS || finalized != 0) return;
  MPI_Comm exit_comm =
      exit_comm_ >= 0 ? MPI_Comm_f2c(static_cast<MPI_Fint>(exit_comm_)) : MPI_COMM_NULL;
  if (size_ > 1 && exit_comm != MPI_COMM_NULL) {
    // Every rank meets here before MPI_Finalize. After all_done, without an exception in flight,
    // the others are on their way (rank 0 may still be merging): wait for them. Otherwise this
    // rank is leaving early and the others may never come (running beds, then blocked in
    // all_done): finalizing would hang them and this rank, so leave MPI alone after a short wait
    // and let the launcher end the job.
    const bool early = !synced_ || std::uncaught_exceptions() > 0;
    MPI_Request request = MPI_REQUEST_NULL;
    if (MPI_Ibarrier(exit_comm, &request) != MPI_SUCCESS) return;
    int met = 0;
    if (!early) {
      met = MPI_Wait(&request, MPI_STATUS_IGNORE) == MPI_SUCCESS;
    } else {
      const auto until = std::chrono::steady_clock::now() + early_exit_wait;
      while (MPI_Test(&request, &met, MPI_STATUS_IGNORE) == MPI_SUCCESS && met == 0 &&
             std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (met == 0) {  // unfinalized on purpose: see above
      std::fprintf(stderr,
                   "porebed study: rank %d of %d stops before the other ranks; "
                   "the MPI launcher will end them\n", rank_, size_);
      return;
    }
  }
  if (exit_comm != MPI_COMM_NULL) MPI_Comm_free(&exit_comm);
  MPI_Finalize();  // errors cannot be reported from a destructor; the process ends anyway
#endif
}

bool Ranks::all_done(bool failed) {
#ifdef PB_WITH_MPI
  if (mpi_) {
    int mine = failed ? 1 : 0, any = 0;
    // The reduction is the barrier: no rank returns before every rank has contributed.
    check_mpi("MPI_Allreduce", MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD));
    synced_ = true;
    return any != 0;
  }
#endif
  synced_ = true;
  return failed;
}

}  // namespace pb::cli
