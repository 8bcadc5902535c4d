#pragma once
// The worker ranks' side of a distributed study (ranks 1..N-1 of an MPI job): evaluate the
// candidates rank 0 sends, with the study it sent before them (study::StudyRunner::evaluate:
// warm-started from the worker's own baseline solution, which it evaluates from rest as rank 0
// does, so every result is the one rank 0 would compute), on the study's threads, until rank 0
// ends the job. Messages: distributed/src/messages.hpp.
namespace rotorstudio::distributed {

// Serves rank 0 until it sends the job's end. Throws std::runtime_error on a message it cannot
// read (the job is then broken: the caller aborts it).
void serveCandidates();

}  // namespace rotorstudio::distributed
