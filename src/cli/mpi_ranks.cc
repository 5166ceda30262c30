#include "cli/mpi_ranks.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hydrofit/errors.h"

#ifdef HYDROFIT_HAVE_MPI
#include <mpi.h>
#endif

namespace hydrofit {
namespace cli {

int LauncherRanks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* v = std::getenv(name);
    if (v != nullptr && *v != '\0') return std::max(0, std::atoi(v));
  }
  // PMIx (Slurm's srun --mpi=pmix) names the rank, not the size
  return std::getenv("PMIX_RANK") != nullptr ? 1 : 0;
}

#ifdef HYDROFIT_HAVE_MPI
namespace {

constexpr int kTagExchange = 1601;  // a worker's result and request
constexpr int kTagRun = 1602;       // the root's answer: the next run
constexpr int kTagFit = 1603;       // a record's residuals and Jacobian

// One message of variable length from `source` (MPI_ANY_SOURCE: any).
std::string Receive(MPI_Comm comm, int source, int tag, int* from) {
  MPI_Status status;
  MPI_Probe(source, tag, comm, &status);
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, tag, comm,
           MPI_STATUS_IGNORE);
  if (from != nullptr) *from = status.MPI_SOURCE;
  return text;
}

void Send(MPI_Comm comm, int dest, int tag, const std::string& text) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag,
           comm);
}

// The text on the root, on every rank.
std::string BroadcastText(MPI_Comm comm, int rank, std::string text) {
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  if (rank != 0) text.assign(static_cast<size_t>(n), '\0');
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  return text;
}

class MpiRanks : public BatchRanks, public FitRanks {
 public:
  MpiRanks() {
    // a communicator of our own, so that no other MPI traffic meets ours
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    MPI_Comm local;
    MPI_Comm_split_type(comm_, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL,
                        &local);
    MPI_Comm_size(local, &local_size_);
    MPI_Comm_free(&local);
  }
  ~MpiRanks() override { MPI_Comm_free(&comm_); }

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  int local_size() const override { return local_size_; }

  std::string Start(const std::string& error, int threads,
                    int* remote_threads) override {
    std::vector<int> counts(static_cast<size_t>(size_));
    MPI_Gather(&threads, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm_);
    if (rank_ == 0) {
      *remote_threads = 0;
      for (int r = 1; r < size_; ++r) *remote_threads += counts[r];
    }
    return Agree(error);
  }

  std::string Agree(const std::string& error) override {
    std::string errors;
    if (rank_ == 0) {
      // the ranks' messages, each once with the ranks that gave it
      std::map<std::string, std::string> by_text;
      std::vector<std::string> order;
      for (int r = 0; r < size_; ++r) {
        const std::string e = r == 0 ? error : Receive(comm_, r, kTagRun, nullptr);
        if (e.empty()) continue;
        if (by_text.count(e) == 0) order.push_back(e);
        std::string& who = by_text[e];
        who += (who.empty() ? "" : ", ") + std::to_string(r);
      }
      for (const std::string& e : order) {
        const std::string& who = by_text[e];
        errors += (errors.empty() ? "" : "; ") +
                  std::string(who.find(',') != std::string::npos ? "ranks "
                                                                 : "rank ") +
                  who + ": " + e;
      }
    } else {
      Send(comm_, 0, kTagRun, error);
    }
    return BroadcastText(comm_, rank_, errors);
  }

  long Exchange(long last, const std::string& result, bool more) override {
    std::lock_guard<std::mutex> lock(mutex_);
    // [last run: 8 bytes][more: 1 byte][the result's text]
    std::string message(9, '\0');
    const std::int64_t l = last;
    std::memcpy(message.data(), &l, 8);
    message[8] = more ? 1 : 0;
    message += result;
    Send(comm_, 0, kTagExchange, message);
    if (!more) return -1;
    std::int64_t next = -1;
    MPI_Recv(&next, 1, MPI_INT64_T, 0, kTagRun, comm_, MPI_STATUS_IGNORE);
    return static_cast<long>(next);
  }

  void Serve(std::atomic<size_t>* next, size_t runs, int remote_threads,
             const std::function<void(int, long, const std::string&)>& store,
             const std::atomic<int>* stop) override {
    int active = remote_threads;
    while (active > 0) {
      // poll, so that this thread takes no core from the root's workers
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, kTagExchange, comm_, &flag, &status);
      if (!flag) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        continue;
      }
      int from = 0;
      const std::string message =
          Receive(comm_, status.MPI_SOURCE, kTagExchange, &from);
      std::int64_t last = -1;
      std::memcpy(&last, message.data(), 8);
      const bool more = message[8] != 0;
      if (last >= 0) store(from, static_cast<long>(last), message.substr(9));
      if (!more) {
        --active;
        continue;
      }
      std::int64_t i = -1;
      if (stop == nullptr || stop->load() == 0) {
        const size_t k = next->fetch_add(1);
        if (k < runs) i = static_cast<std::int64_t>(k);
      }
      MPI_Send(&i, 1, MPI_INT64_T, from, kTagRun, comm_);
      if (i < 0) --active;
    }
  }

  std::string Finish(const std::string& outcome) override {
    return BroadcastText(comm_, rank_, outcome);
  }

  std::string Broadcast(const std::string& text) override {
    // the length by a non-blocking broadcast, waited for in naps, so that a
    // rank waiting for the root's next request takes no core from its work
    long long n = static_cast<long long>(text.size());
    MPI_Request request;
    MPI_Ibcast(&n, 1, MPI_LONG_LONG, 0, comm_, &request);
    int done = 0;
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      MPI_Test(&request, &done, MPI_STATUS_IGNORE);
    }
    std::string out = rank_ == 0 ? text : std::string(static_cast<size_t>(n), '\0');
    MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, comm_);
    return out;
  }

  void SendToRoot(const std::string& bytes) override {
    std::lock_guard<std::mutex> lock(mutex_);
    Send(comm_, 0, kTagFit, bytes);
  }

  std::string ReceiveAny() override {
    return Receive(comm_, MPI_ANY_SOURCE, kTagFit, nullptr);
  }

 private:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1, local_size_ = 1;
  std::mutex mutex_;  // one exchange at a time from this rank's threads
};

}  // namespace
#endif  // HYDROFIT_HAVE_MPI

MpiJob::MpiJob() {
  const int announced = LauncherRanks();
  if (announced == 0) return;
#ifdef HYDROFIT_HAVE_MPI
  int provided = 0;
  // MPI calls come from one thread at a time (Exchange holds a lock)
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  initialised_ = true;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) return;
  if (provided < MPI_THREAD_SERIALIZED) {
    MPI_Finalize();
    initialised_ = false;
    throw InputError(
        "this MPI library gives threads level " + std::to_string(provided) +
        "; expected MPI_THREAD_SERIALIZED (" +
        std::to_string(MPI_THREAD_SERIALIZED) +
        ") or more, so that a rank's threads can take runs in turn");
  }
  auto ranks = std::make_unique<MpiRanks>();
  fit_ranks_ = ranks.get();
  ranks_ = std::move(ranks);
#else
  if (announced > 1) {
    throw InputError(
        "started as one of " + std::to_string(announced) +
        " ranks of an MPI job, but this hydrofit was built without MPI (cmake "
        "found none: Debian's libopenmpi-dev), so every rank would run the "
        "whole command into the same DIR; expected a build with MPI, or one "
        "process (--threads N uses the cores of one machine)");
  }
#endif
}

MpiJob::~MpiJob() {
  fit_ranks_ = nullptr;
  ranks_.reset();
#ifdef HYDROFIT_HAVE_MPI
  if (initialised_) MPI_Finalize();
#endif
}

}  // namespace cli
}  // namespace hydrofit
