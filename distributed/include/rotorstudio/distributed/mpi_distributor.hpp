#pragma once
// MpiCandidateDistributor: rank 0's side of a distributed study. Each batch's candidates go, one
// at a time as they free up, to this process's own threads (the study's `threads`) and to the
// worker ranks (a chunk of the study's `threads` candidates each: ranks x threads); scheduling is
// dynamic, since a free-wake candidate costs 0.1-2 s. A worker is sent each study once (its
// rotor, model and budget), before the run's baseline, and evaluates its own baseline meanwhile.
// Results are those of a single process (candidate_distributor.hpp): where a candidate was
// evaluated changes nothing.
//
// Several runs may evaluate their batches at once, each from its own thread (`reproduce`'s
// independent runs): a rank that finishes a chunk takes the next one of whichever batch hands
// it out first, so no rank waits for one run's generation to end while another has work. This
// process's own evaluations are shared the same way: at most `threads` at once (the largest of
// the studies') over every batch. Every MPI call is made under one lock (MPI_THREAD_SERIALIZED).
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "rotorstudio/study/candidate_distributor.hpp"
#include "rotorstudio/study/evaluation_slots.hpp"

namespace rotorstudio::distributed {

class MpiCandidateDistributor final : public study::CandidateDistributor {
 public:
  // Ranks 1 to ranks - 1 of MPI_COMM_WORLD are the workers (each in serveCandidates()).
  explicit MpiCandidateDistributor(int ranks);
  ~MpiCandidateDistributor() override;
  MpiCandidateDistributor(const MpiCandidateDistributor&) = delete;
  MpiCandidateDistributor& operator=(const MpiCandidateDistributor&) = delete;

  void prepare(const study::StudySpec& study, const std::string& model_key) override;
  // Thread-safe: batches of several runs may be evaluated at once.
  std::vector<std::optional<study::DesignResult>> evaluate(
      const study::StudySpec& study, const std::string& model_key,
      std::span<const model::DesignVector> designs, const LocalEvaluation& local,
      std::stop_token stop) override;

  int workers() const { return ranks_ - 1; }
  // Whether this process evaluates candidates too (the default); without, only the workers do
  // (what the round-trip benchmark measures). A job of one rank always evaluates here.
  void setEvaluateHere(bool evaluate_here) { evaluate_here_ = evaluate_here || ranks_ < 2; }
  // How many candidates each rank evaluated so far (rank 0: this process's threads).
  std::vector<std::size_t> evaluatedByRank() const;
  // Ends the workers' service (once; the destructor does it if not done).
  void stopWorkers();

  struct Batch;  // one evaluate() call's candidates (mpi_distributor.cpp)

 private:
  // The id the workers know `study` by, sending it to them first if it is new. Under mpi_.
  std::uint64_t studyId(const study::StudySpec& study, const std::string& model_key);
  // One round of `batch`'s exchange with the workers, under mpi_: its candidates handed to idle
  // workers, then one waiting message (of any batch) received. Whether a message came.
  bool exchange(Batch& batch);

  const int ranks_;
  bool evaluate_here_ = true;

  mutable std::mutex mpi_;           // every MPI call and the members below
  std::vector<Batch*> working_for_;  // per rank: the batch of its chunk in flight, or null
  std::vector<std::size_t> evaluated_;
  std::map<std::string, std::uint64_t> study_ids_;
  bool stopped_ = false;

  study::EvaluationSlots local_slots_;  // the largest `threads` of the studies so far
};

}  // namespace rotorstudio::distributed
