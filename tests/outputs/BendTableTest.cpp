// The bend table of a hand-made route against hand-computed XYZ and LRA values.
#include <gtest/gtest.h>

#include <sstream>

#include "result/ResultTestSupport.h"
#include "flexroute/common/Errors.h"
#include "flexroute/outputs/BendTable.h"

using namespace flexroute;
using flexroute::kPi;

TEST(BendTable, ThreeBendsInDifferentPlanesMatchHandComputedLRA)
{
    const BendTable table = computeBendTable(test::threeBendRoute());
    ASSERT_EQ(table.bends.size(), 3u);
    // XYZ: polyline corners and end points.
    EXPECT_TRUE(table.startPoint.isApprox(Eigen::Vector3d(0, 0, 0)));
    EXPECT_LT((table.bends[0].corner - Eigen::Vector3d(100, 0, 0)).norm(), 1e-9);
    EXPECT_LT((table.bends[1].corner - Eigen::Vector3d(100, 100, 0)).norm(), 1e-9);
    EXPECT_LT((table.bends[2].corner - Eigen::Vector3d(100, 100, 100)).norm(), 1e-9);
    EXPECT_LT((table.endPoint - Eigen::Vector3d(0, 100, 100)).norm(), 1e-9);
    // L = |P_i − P_(i−1)| − t_(i−1) − t_i with t = 20·tan 45° = 20 (the first straight is two merged lines).
    EXPECT_NEAR(table.bends[0].feed, 80.0, 1e-9);
    EXPECT_NEAR(table.bends[1].feed, 60.0, 1e-9);
    EXPECT_NEAR(table.bends[2].feed, 60.0, 1e-9);
    EXPECT_NEAR(table.finalStraight, 80.0, 1e-9);
    for (const Bend &bend : table.bends)
    {
        EXPECT_NEAR(bend.angle, kPi / 2, 1e-12);
        EXPECT_NEAR(bend.radius, 20.0, 1e-12);
        EXPECT_NEAR(bend.tangentLength, 20.0, 1e-9);
    }
    // n1 = x × y = z, n2 = y × z = x, n3 = z × (−x) = −y. R2: z → x about y is +90°; R3: x → −y about z is −90°.
    EXPECT_EQ(table.bends[0].rotation, 0.0);
    EXPECT_NEAR(table.bends[1].rotation, kPi / 2, 1e-12);
    EXPECT_NEAR(table.bends[2].rotation, -kPi / 2, 1e-12);
    EXPECT_NEAR(table.cutLength, 280.0 + 3 * 20.0 * kPi / 2, 1e-9);
    EXPECT_NEAR(table.cutLength, test::threeBendRoute().length(), 1e-9);
}

TEST(BendTable, NonRightAnglesAndMixedRadii)
{
    // +x, a 60° bend about +z (CLR 30), then a 90° bend up to +z (CLR 20), from explicit corners.
    const Eigen::Vector3d d0 = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d d1(std::cos(kPi / 3), std::sin(kPi / 3), 0);
    const Eigen::Vector3d d2 = Eigen::Vector3d(0, 0, 1);  // d1 · d2 = 0: a 90° bend in a vertical plane
    const Eigen::Vector3d p1(100, 0, 0), p2 = p1 + 120.0 * d1;
    const double t1 = 30 * std::tan(kPi / 6), t2 = 20.0;
    Route route;
    route.append(ConstructionSegment::bendAtCorner(p1, d0, d1, 30.0, 100.0, 60.0));
    route.append(ConstructionSegment::bendAtCorner(p2, d1, d2, 20.0, 60.0, 50.0));
    const BendTable table = computeBendTable(route);
    ASSERT_EQ(table.bends.size(), 2u);
    EXPECT_NEAR(table.bends[0].angle, kPi / 3, 1e-12);
    EXPECT_NEAR(table.bends[1].angle, kPi / 2, 1e-12);
    EXPECT_NEAR(table.bends[0].feed, 100.0 - t1, 1e-9);
    EXPECT_NEAR(table.bends[1].feed, 120.0 - t1 - t2, 1e-9);
    EXPECT_NEAR(table.finalStraight, 50.0 - t2, 1e-9);
    // n1 = +z; n2 = unit(d1 × z) = (sin60, −cos60, 0); z × n2 = +d1, so R2 = +90° about d1.
    EXPECT_NEAR(table.bends[1].rotation, kPi / 2, 1e-12);
    EXPECT_LT((table.bends[1].corner - p2).norm(), 1e-9);
}

TEST(BendTable, CsvStatesConventionAndHoldsRows)
{
    const std::string csv = bendTableCsv(computeBendTable(test::threeBendRoute()));
    EXPECT_NE(csv.find("R sign convention"), std::string::npos);
    EXPECT_NE(csv.find("XYZ,2,100.000000,100.000000,0.000000,20.000000"), std::string::npos) << csv;
    EXPECT_NE(csv.find("LRA,2,60.000000,90.000000,90.000000,20.000000"), std::string::npos) << csv;
    EXPECT_NE(csv.find("LRA,3,60.000000,-90.000000,90.000000,20.000000"), std::string::npos) << csv;
    EXPECT_NE(csv.find("LRA,final,80.000000,,,"), std::string::npos) << csv;
    std::istringstream lines(csv);
    std::string line;
    int xyz = 0, lra = 0;
    while (std::getline(lines, line))
    {
        xyz += line.rfind("XYZ,", 0) == 0;
        lra += line.rfind("LRA,", 0) == 0;
    }
    EXPECT_EQ(xyz, 1 + 5);  // header + start, three corners, end
    EXPECT_EQ(lra, 1 + 4);  // header + three bends + final
}

TEST(BendTable, SplitArcOnOneCircleIsOneBend)
{
    const Eigen::Vector3d start = Eigen::Vector3d::Zero(), x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
    std::vector<CurvePiece> pieces{CurvePiece::makeLine(start, x, 10.0)};
    pieces.push_back(CurvePiece::makeArc(pieces.back().end, x, y, 25.0, kPi / 4));
    pieces.push_back(CurvePiece::makeArc(pieces.back().end, pieces.back().endTangent,
                                         (pieces.back().center - pieces.back().end).normalized(), 25.0, kPi / 4));
    pieces.push_back(CurvePiece::makeLine(pieces.back().end, pieces.back().endTangent, 5.0));
    const BendTable table = computeBendTable(pieces);
    ASSERT_EQ(table.bends.size(), 1u);
    EXPECT_NEAR(table.bends[0].angle, kPi / 2, 1e-12);
    EXPECT_LT((table.bends[0].corner - Eigen::Vector3d(35, 0, 0)).norm(), 1e-9);
    EXPECT_THROW(computeBendTable(std::vector<CurvePiece>{}), InvalidArgument);
}
