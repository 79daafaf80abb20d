#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "polyform/formation/formation_law.hpp"
#include "polyform/formation/law.hpp"

namespace polyform {
namespace {

TEST(LawRegistry, PaperIsTheFormationLawBehindTheInterface) {
  LawParams params;
  params.barrier_range = 6.0;
  params.k_barrier = 20.0;
  const std::vector<Agent> agents{{{0, 0}, {1, 0}}, {{15, 2}, {0, 1}}, {{5, 18}, {0, 0}}, {{-4, 9}, {0.5, -0.5}}};
  const CentreState centre{{3, 3}, {0.2, 0}};
  const std::vector<Circle> obstacles{{{30, 0}, 4.0}};

  const std::unique_ptr<Law> law = make_law("paper", params);
  FormationLaw direct(params);
  std::vector<Eigen::Vector2d> u;
  std::vector<Eigen::Vector2d> expected;
  law->compute(agents, centre, obstacles, u);
  direct.compute(agents, centre, obstacles, expected);
  ASSERT_EQ(u.size(), agents.size());
  for (std::size_t i = 0; i < u.size(); ++i) EXPECT_EQ(u[i], expected[i]) << i;
  EXPECT_EQ(law->energy(agents, centre, obstacles).H, direct.energy(agents, centre, obstacles).H);
  EXPECT_NE(u[0], Eigen::Vector2d::Zero());
}

TEST(LawRegistry, AnUnknownNameListsTheKnownOnes) {
  EXPECT_EQ(law_names().front(), "paper");
  try {
    (void)make_law("gossip", LawParams{});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("\"gossip\""), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"paper\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace polyform
