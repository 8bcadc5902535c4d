#pragma once
// MpiCandidateDistributor: rank 0's side of a distributed study. Each batch's candidates go, one
// at a time as they free up, to this process's own threads (the study's `threads`) and to the
// worker ranks (a chunk of the study's `threads` candidates each: ranks x threads); scheduling is
// dynamic, since a free-wake candidate costs 0.1-2 s. A worker is sent each study once (its
// rotor, model and budget), before the run's baseline, and evaluates its own baseline meanwhile.
// Results are those of a single process (candidate_distributor.hpp): where a candidate was
// evaluated changes nothing. Only the thread that made the MpiJob may use it (MPI_THREAD_FUNNELED).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "rotorstudio/study/candidate_distributor.hpp"

namespace rotorstudio::distributed {

class MpiCandidateDistributor final : public study::CandidateDistributor {
 public:
  // Ranks 1 to ranks - 1 of MPI_COMM_WORLD are the workers (each in serveCandidates()).
  explicit MpiCandidateDistributor(int ranks);
  ~MpiCandidateDistributor() override;
  MpiCandidateDistributor(const MpiCandidateDistributor&) = delete;
  MpiCandidateDistributor& operator=(const MpiCandidateDistributor&) = delete;

  void prepare(const study::StudySpec& study, const std::string& model_key) override;
  std::vector<std::optional<study::DesignResult>> evaluate(
      const study::StudySpec& study, const std::string& model_key,
      std::span<const model::DesignVector> designs, const LocalEvaluation& local,
      std::stop_token stop) override;

  int workers() const { return ranks_ - 1; }
  // Whether this process evaluates candidates too (the default); without, only the workers do
  // (what the round-trip benchmark measures). A job of one rank always evaluates here.
  void setEvaluateHere(bool evaluate_here) { evaluate_here_ = evaluate_here || ranks_ < 2; }
  // How many candidates each rank evaluated so far (rank 0: this process's threads).
  const std::vector<std::size_t>& evaluatedByRank() const { return evaluated_; }
  // Ends the workers' service (once; the destructor does it if not done).
  void stopWorkers();

 private:
  // The id the workers know `study` by, sending it to them first if it is new.
  std::uint64_t studyId(const study::StudySpec& study, const std::string& model_key);

  int ranks_;
  bool evaluate_here_ = true;
  std::vector<std::size_t> evaluated_;
  std::map<std::string, std::uint64_t> study_ids_;
  bool stopped_ = false;
};

}  // namespace rotorstudio::distributed
