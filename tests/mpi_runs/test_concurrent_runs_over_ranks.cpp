// Runs that go on at once through one MpiCandidateDistributor (`reproduce`'s independent runs
// over the ranks of a job, docs/cluster.md): each gives exactly what it gives alone in one
// process, and every worker rank evaluated candidates. CTest starts this program under
// `mpirun -n 3`; rank 0 runs the tests, the other ranks serve candidates until it ends.
#include <gtest/gtest.h>

#include <memory>

#include "rotorstudio/distributed/mpi_distributor.hpp"
#include "rotorstudio/distributed/mpi_job.hpp"
#include "rotorstudio/distributed/mpi_worker.hpp"
#include "support/concurrent_runs.hpp"

using namespace rotorstudio;

namespace {

std::shared_ptr<distributed::MpiCandidateDistributor> distributor;

}  // namespace

TEST(ConcurrentRunsOverRanks, EachRunGivesItsRunAloneAndEveryRankWorks) {
  ASSERT_TRUE(distributor) << "run under mpirun with at least two ranks";
  const std::vector<study::StudySpec> studies = {test::smallStudy(17, 1), test::smallStudy(18, 2),
                                                 test::smallStudy(19, 1), test::smallStudy(20, 1)};
  const std::vector<std::string> alone = test::runAlone(studies);
  const std::vector<std::string> together = test::runTogether(studies, distributor);
  ASSERT_EQ(together.size(), alone.size());
  for (std::size_t k = 0; k < alone.size(); ++k)
    EXPECT_EQ(together[k], alone[k]) << "run of seed " << studies[k].ga.seed;
  const std::vector<std::size_t> by_rank = distributor->evaluatedByRank();
  ASSERT_EQ(static_cast<int>(by_rank.size()), distributor->workers() + 1);
  for (std::size_t rank = 0; rank < by_rank.size(); ++rank)
    EXPECT_GT(by_rank[rank], 0u) << "rank " << rank;
}

int main(int argc, char** argv) {
  distributed::MpiJob job(argc, argv);
  if (job.rank() > 0) {
    distributed::serveCandidates();
    return 0;
  }
  ::testing::InitGoogleTest(&argc, argv);
  if (job.size() > 1)
    distributor = std::make_shared<distributed::MpiCandidateDistributor>(job.size());
  const int failed = RUN_ALL_TESTS();
  distributor.reset();  // ends the workers' service before the job ends
  return failed;
}
