// Runs that go on at once in one process (`reproduce`'s independent runs without MPI) through a
// SharedThreadsDistributor: each gives exactly what it gives alone, whatever else shares the
// threads.
#include <gtest/gtest.h>

#include <memory>

#include "rotorstudio/study/shared_threads_distributor.hpp"
#include "support/concurrent_runs.hpp"

using namespace rotorstudio;

TEST(ConcurrentRuns, RunsSharingTwoThreadsEachGiveTheirRunAlone) {
  const std::vector<study::StudySpec> studies = {test::smallStudy(17, 2), test::smallStudy(18, 2),
                                                 test::smallStudy(19, 1)};
  const std::vector<std::string> alone = test::runAlone(studies);
  const std::vector<std::string> together =
      test::runTogether(studies, std::make_shared<study::SharedThreadsDistributor>(2));
  ASSERT_EQ(together.size(), alone.size());
  for (std::size_t k = 0; k < alone.size(); ++k)
    EXPECT_EQ(together[k], alone[k]) << "run of seed " << studies[k].ga.seed;
  EXPECT_NE(alone[0], alone[1]);  // the seeds do make different runs
}
