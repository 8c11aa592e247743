// SPDX-License-Identifier: MIT
#pragma once

// Episode collection on MPI ranks (built only with RC2D_WITH_MPI; `rc2d learn --mpi` under
// mpirun). Rank 0 owns the trainer and writes every file; for each collection it sends the
// spec, the current value function (the value-file format, valuefn/value_file.h) and the job
// list to every rank; rank r runs jobs r, r + size, r + 2 size, ... on its threads and sends
// the episodes back (learning/episode_codec.h) to every rank; rank 0 puts them in job order. A
// result depends only on its job, so the model is the one a single process makes
// (learning/episode_pool.h). TD(1) changes V between small batches: there the other ranks
// apply the same td1Update to the episodes they received instead of receiving V again.

#include "learning/episode_pool.h"

namespace rc2d::learn {

/// This process's part in an MPI run: MPI_Init_thread (MPI calls from the main thread only)
/// on construction, MPI_Finalize on destruction. One per process.
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

/// Rank 0's pool. Construct it first thing on rank 0: its destructor releases the other ranks
/// (serveEpisodeJobs returns there), so every way out of rank 0, errors included, ends them.
class MpiEpisodePool : public EpisodePool {
public:
    /// check_every: on TD(1) follow-ups (CollectSpec::td1_followup) every check_every-th still
    /// sends the value file, which each rank compares with its own copy (a difference ends the
    /// run with an error instead of training on a drifted copy).
    explicit MpiEpisodePool(const MpiSession& session, int check_every = 32);
    ~MpiEpisodePool() override;
    MpiEpisodePool(const MpiEpisodePool&) = delete;
    MpiEpisodePool& operator=(const MpiEpisodePool&) = delete;
    /// Worker threads on every rank (sent with each collection); default 1.
    void setThreadsPerRank(int threads) { threads_ = threads; }
    /// Throws std::runtime_error with the first failing rank's message if a rank could not run
    /// its jobs; stop() is polled by rank 0's share only (the others finish theirs).
    std::vector<TrainingEpisode> run(const CollectSpec& spec, const valuefn::ValueFunction& v,
                                     const std::vector<EpisodeJob>& jobs,
                                     const std::function<bool()>& stop) override;

private:
    const MpiSession& session_;
    int check_every_;
    int threads_ = 1;
    bool ranks_have_last_ = false;  ///< every rank holds the previous collection's episodes
    long long followups_ = 0;
    TrainingModelCache models_;
};

/// Ranks other than 0: run the share of every collection rank 0 sends until its pool is
/// destroyed. Waiting sleeps instead of spinning, so an idle rank leaves its core to rank 0's
/// fit. A rank's failure (an exception while running its jobs) goes back to rank 0 as a message.
void serveEpisodeJobs(const MpiSession& session);

}  // namespace rc2d::learn
