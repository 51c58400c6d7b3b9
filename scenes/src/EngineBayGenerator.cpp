#include "EngineBayGenerator.h"

#include "EngineBayLayout.h"
#include "flexroute/scenes/CatmullRomSpline.h"
#include "flexroute/scenes/TriangleDistance.h"
#include "flexroute/common/Constants.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace flexroute::scenes
{
    namespace layout = engine_bay_layout;

    namespace
    {
        constexpr int fixedHoseCount = 9;
        constexpr int totalHoseCount = 20;
        constexpr int boltAttempts = 320;
        constexpr int bracketAttempts = 110;
        constexpr int hoseAttempts = 400;
        constexpr double placementStep = 10.0;  // [mm] spline step of the clutter checks, detail-independent
        constexpr double keepOutStep = 25.0;    // [mm] corridor chords of the keep-out test (1.3 mm off a 60 mm arc)

        using V = Eigen::Vector3d;

        AxisAlignedBox boxOf(const V &low, const V &high)
        {
            AxisAlignedBox box;
            box.extend(low);
            box.extend(high);
            return box;
        }

        double pointSegmentDistance(const V &p, const V &a, const V &b)
        {
            const V ab = b - a;
            const double s = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
            return (a + s * ab - p).norm();
        }

        /** Rotation whose columns are a frame with third column \e normal and first column at \e angle. */
        Eigen::Matrix3d frameAround(const V &normal, double angle)
        {
            const V w = normal.normalized();
            const V u0 = MeshBuilder::perpendicular(w);
            const V v0 = w.cross(u0);
            Eigen::Matrix3d axes;
            axes.col(0) = std::cos(angle) * u0 + std::sin(angle) * v0;
            axes.col(2) = w;
            axes.col(1) = w.cross(axes.col(0));
            return axes;
        }
    }  // namespace

    EngineBayTessellation EngineBayTessellation::of(SceneDetail detail)
    {
        if (detail == SceneDetail::Small)
            return {24, 8, 8, 10, 30.0, 60.0, 20.0, 4};
        return {256, 32, 40, 64, 3.0, 6.0, 1.6, 48};
    }

    EngineBayGenerator::EngineBayGenerator(const EngineBayOptions &options)
      : tessellation_(EngineBayTessellation::of(options.detail)), random_(options.seed), builder_(soup_)
    {
        for (const layout::CorridorDesign &design : layout::corridorDesigns())
            corridorPaths_.push_back(layout::filletedCenterLine(design.corners, layout::minBendRadius, keepOutStep));

        solids_ = {boxOf({250, -192, 120}, {718, 192, 700}),     // block, head, cover, coils, oil pan
                   boxOf({290, -325, 530}, {720, -160, 705}),    // intake plenum and runners
                   boxOf({290, 160, 380}, {660, 300, 560}),      // exhaust runners and collector
                   boxOf({560, -355, 235}, {758, -225, 377}),    // compressor and clutch
                   boxOf({640, 140, 380}, {752, 260, 500}),      // alternator
                   boxOf({828, -310, 200}, {872, 310, 640}),     // radiator
                   boxOf({882, -372, 220}, {914, 372, 610}),     // condenser
                   boxOf({765, -250, 170}, {830, 250, 670}),     // fan and shroud
                   boxOf({30, 280, 220}, {190, 440, 440}),       // battery
                   boxOf({650, 260, 480}, {820, 430, 650}),      // air box
                   boxOf({0, 195, 475}, {290, 405, 685}),        // brake booster and master cylinder
                   boxOf({200, -510, 240}, {360, -350, 700}),    // strut towers
                   boxOf({200, 350, 240}, {360, 510, 700}),
                   boxOf({60, -420, 300}, {200, -330, 420})};    // engine control unit

        hosePatches_ = {{{10, 0, 420}, {0, 440, 0}, {0, 0, 280}, {1, 0, 0}},        // firewall
                        {{475, -193, 350}, {190, 0, 0}, {0, 0, 110}, {0, -1, 0}},   // block, right side
                        {{475, 193, 330}, {190, 0, 0}, {0, 0, 100}, {0, 1, 0}},     // block, left side
                        {{475, 0, 641}, {180, 0, 0}, {0, 110, 0}, {0, 0, 1}},       // valve cover
                        {{249, 0, 380}, {0, 140, 0}, {0, 0, 130}, {-1, 0, 0}},      // block, rear
                        {{500, -470, 241}, {440, 0, 0}, {0, 20, 0}, {0, 0, 1}},     // right frame rail
                        {{500, 470, 241}, {440, 0, 0}, {0, 20, 0}, {0, 0, 1}},      // left frame rail
                        {{850, 311, 420}, {0, 0, 170}, {16, 0, 0}, {0, 1, 0}},      // radiator tank
                        {{280, -430, 701}, {40, 0, 0}, {0, 40, 0}, {0, 0, 1}},      // right strut top
                        {{280, 430, 701}, {40, 0, 0}, {0, 40, 0}, {0, 0, 1}},       // left strut top
                        {{649, 345, 565}, {0, 75, 0}, {0, 0, 75}, {-1, 0, 0}},      // air box, rear
                        {{110, 360, 421}, {70, 0, 0}, {0, 70, 0}, {0, 0, 1}}};      // battery top

        clutterPatches_ = hosePatches_;
        clutterPatches_.push_back({{475, -171, 525}, {210, 0, 0}, {0, 0, 3}, {0, -1, 0}});   // head flange
        clutterPatches_.push_back({{475, 171, 525}, {210, 0, 0}, {0, 0, 3}, {0, 1, 0}});
        clutterPatches_.push_back({{490, 0, 119}, {180, 0, 0}, {0, 140, 0}, {0, 0, -1}});    // oil pan
        clutterPatches_.push_back({{719, 0, 560}, {0, 150, 0}, {0, 0, 30}, {1, 0, 0}});      // timing cover
        clutterPatches_.push_back({{500, -439, 180}, {440, 0, 0}, {0, 0, 50}, {0, 1, 0}});   // rail inner faces
        clutterPatches_.push_back({{500, 439, 180}, {440, 0, 0}, {0, 0, 50}, {0, -1, 0}});
        clutterPatches_.push_back({{850, 0, 641}, {0, 290, 0}, {16, 0, 0}, {0, 0, 1}});      // radiator top
        clutterPatches_.push_back({{30, 0, 150}, {0, 480, 0}, {20, 0, 0}, {0, 0, 1}});       // firewall floor
    }

    TriangleSoup EngineBayGenerator::build()
    {
        soup_.reserve(1300000);
        addFirewall();
        addFrame();
        addEngineBlock();
        addCylinderHead();
        addFrontDrive();
        addCompressor();
        addIntake();
        addExhaust();
        addRadiator();
        addCondenser();
        addFan();
        addAncillaries();
        addFixedHoses();
        addRandomHoses();
        addBrackets();
        addBolts();
        return std::move(soup_);
    }

    void EngineBayGenerator::addFirewall()
    {
        struct Bump
        {
            double y, z, width, height;
        };
        std::vector<Bump> bumps;
        for (int i = 0; i < 6; ++i)
            bumps.push_back({random_.uniform(-450, 450), random_.uniform(150, 700), random_.uniform(60, 160),
                             random_.uniform(-6, 6)});
        auto firewall = [&](double u, double v) {
            const double y = -520.0 + 1040.0 * u, z = 60.0 + 700.0 * v;
            double x = 0.0;
            for (const Bump &bump : bumps)
            {
                const double r2 = ((y - bump.y) * (y - bump.y) + (z - bump.z) * (z - bump.z)) / (bump.width * bump.width);
                x += bump.height * std::exp(-r2);
            }
            return V(x, y, z);
        };
        const double cell = tessellation_.cellSize;
        builder_.surface(firewall, static_cast<int>(std::ceil(1040.0 / cell)), static_cast<int>(std::ceil(700.0 / cell)));
        // A transmission tunnel bulge at the bottom centre.
        builder_.surface(
            [&](double u, double v) {
                const double angle = kPi * u, length = 240.0 * v;
                return V(length, 130.0 * std::cos(angle), 60.0 + 110.0 * std::sin(angle));
            },
            tessellation_.largeSegments / 2, static_cast<int>(std::ceil(240.0 / cell)));
    }

    void EngineBayGenerator::addFrame()
    {
        const double cell = tessellation_.cellSize;
        for (const double side : {-1.0, 1.0})
        {
            builder_.alignedBox({-40, side > 0 ? 440.0 : -500.0, 120}, {1020, side > 0 ? 500.0 : -440.0, 240}, cell);
            builder_.revolve({280, side * 430.0, 240}, V::UnitZ(),
                             {{0, 0}, {80, 0}, {80, 420}, {70, 455}, {30, 460}, {30, 470}, {0, 470}},
                             tessellation_.largeSegments);
        }
        builder_.alignedBox({840, -440, 150}, {900, 440, 200}, cell);  // front cross member under the radiator
    }

    void EngineBayGenerator::addEngineBlock()
    {
        const double cell = tessellation_.cellSize;
        builder_.alignedBox({250, -180, 200}, {700, 180, 520}, cell);
        builder_.alignedBox({300, -150, 120}, {680, 150, 200}, cell);  // oil pan
        for (const double side : {-1.0, 1.0})
        {
            for (int k = 0; k <= 10; ++k)
            {
                const double x = 272.0 + 40.0 * k;
                builder_.alignedBox({x - 3, side > 0 ? 180.0 : -192.0, 220}, {x + 3, side > 0 ? 192.0 : -180.0, 500},
                                    cell);
            }
            builder_.alignedBox({258, side > 0 ? 180.0 : -190.0, 437}, {692, side > 0 ? 190.0 : -180.0, 443}, cell);
        }
        // Six bores with their pistons at seeded crank angles.
        const double crank = random_.uniform(0.0, 2.0 * kPi);
        for (int k = 0; k < 6; ++k)
        {
            const V base(295.0 + 72.0 * k, 0.0, 200.0);
            builder_.revolve(base, V::UnitZ(), {{43, 60}, {43, 320}}, tessellation_.largeSegments);
            const double crown = 240.0 + 40.0 * std::cos(crank + k * 2.0 * kPi / 3.0);
            builder_.revolve(base, V::UnitZ(), {{0, crown}, {42, crown}, {42, crown - 70}},
                             tessellation_.largeSegments);
        }
    }

    void EngineBayGenerator::addCylinderHead()
    {
        const double cell = tessellation_.cellSize;
        builder_.alignedBox({255, -170, 520}, {695, 170, 600}, cell);
        builder_.alignedBox({265, -150, 600}, {685, 150, 640}, cell);  // valve cover
        for (int k = 0; k < 6; ++k)
        {
            const V base(295.0 + 72.0 * k, 0.0, 640.0);
            builder_.revolve(base, V::UnitZ(), {{0, 0}, {16, 0}, {16, 45}, {22, 48}, {22, 58}, {0, 58}},
                             tessellation_.smallSegments);
            builder_.alignedBox(base + V(-8, 20, 40), base + V(8, 40, 54), cell);  // connector
        }
        builder_.revolve({560, 60, 640}, V::UnitZ(), {{0, 0}, {30, 0}, {30, 30}, {35, 30}, {35, 40}, {0, 40}},
                         tessellation_.smallSegments * 2);  // oil filler cap
    }

    void EngineBayGenerator::pulley(const V &base, double radius, double width, int grooves)
    {
        std::vector<Eigen::Vector2d> profile{{0, 0}, {radius, 0}};
        const double pitch = width / (grooves + 1);
        for (int g = 0; g < grooves; ++g)
        {
            const double start = pitch * (g + 0.5);
            profile.push_back({radius, start});
            profile.push_back({radius - 4.0, start + 0.5 * pitch});
        }
        profile.push_back({radius, width - 0.5 * pitch});
        profile.push_back({radius, width});
        profile.push_back({0.35 * radius, width});
        profile.push_back({0.35 * radius, width + 8.0});  // hub
        profile.push_back({0, width + 8.0});
        builder_.revolve(base, V::UnitX(), profile, tessellation_.largeSegments);
    }

    void EngineBayGenerator::addFrontDrive()
    {
        builder_.alignedBox({700, -170, 210}, {718, 170, 600}, tessellation_.cellSize);  // timing cover
        pulley({722, 0, 270}, 90, 34, 6);     // crank
        pulley({722, 60, 480}, 60, 30, 6);    // water pump
        pulley({722, 200, 440}, 35, 30, 6);   // alternator
        pulley({722, -90, 470}, 35, 26, 0);   // idler
        pulley({722, 130, 320}, 35, 26, 0);   // tensioner
        // Alternator body with cooling ribs.
        std::vector<Eigen::Vector2d> body{{0, 0}, {55, 0}};
        for (int rib = 0; rib < 8; ++rib)
        {
            body.push_back({55, 8.0 + 9.0 * rib});
            body.push_back({60, 10.0 + 9.0 * rib});
            body.push_back({60, 13.0 + 9.0 * rib});
            body.push_back({55, 15.0 + 9.0 * rib});
        }
        body.push_back({55, 82});
        body.push_back({0, 82});
        builder_.revolve({640, 200, 440}, V::UnitX(), body, tessellation_.largeSegments);
    }

    void EngineBayGenerator::addCompressor()
    {
        const V axis = layout::compressorAxisPoint;
        builder_.revolve(axis, V::UnitX(),
                         {{0, 0}, {55, 0}, {60, 5}, {65, 12}, {65, 148}, {62, 155}, {58, 162}, {0, 162}},
                         tessellation_.largeSegments);
        pulley(axis + V(162, 0, 0), 60, 36, 6);  // magnetic clutch
        const int small = tessellation_.smallSegments;
        // Discharge boss with its hex fitting; the start port stands off its top.
        const V boss(layout::dischargeBossAxis.x(), layout::dischargeBossAxis.y(), layout::dischargeBossTop - 20.0);
        builder_.revolve(boss, V::UnitZ(), {{0, 0}, {12, 0}, {12, 20}, {0, 20}}, small);
        builder_.revolve(boss + V(0, 0, 3), V::UnitZ(), {{0, 0}, {17, 0}, {17, 8}, {0, 8}}, 6);
        // Suction boss.
        builder_.revolve({590, -290, 355}, V::UnitZ(), {{0, 0}, {14, 0}, {14, 22}, {0, 22}}, small);
        builder_.revolve({590, -290, 358}, V::UnitZ(), {{0, 0}, {19, 0}, {19, 8}, {0, 8}}, 6);
        // Mounting brackets to the block and ears.
        const double cell = tessellation_.cellSize;
        builder_.alignedBox({580, -232, 270}, {600, -180, 330}, cell);
        builder_.alignedBox({690, -232, 270}, {710, -180, 330}, cell);
        builder_.alignedBox({575, -300, 225}, {605, -280, 240}, cell);
    }

    void EngineBayGenerator::hose(const std::vector<V> &controlPoints, double radius, int sides)
    {
        builder_.tube(CatmullRomSpline(controlPoints).sample(tessellation_.tubeStep), radius, sides, false);
    }

    void EngineBayGenerator::addIntake()
    {
        const int sides = tessellation_.ductSides;
        builder_.tube(CatmullRomSpline({{290, -280, 660}, {660, -280, 660}}).sample(tessellation_.tubeStep), 45, sides,
                      true);                                                                 // plenum
        builder_.revolve({660, -280, 660}, V::UnitX(), {{0, 0}, {36, 0}, {36, 52}, {42, 52}, {42, 60}, {0, 60}},
                         tessellation_.largeSegments);                                       // throttle body
        for (int i = 0; i < 6; ++i)
        {
            const double x = 310.0 + 64.0 * i;
            hose({{x, -170, 545}, {x, -215, 548}, {x, -250, 575}, {x, -272, 625}}, 20, sides);
        }
        hose({{722, -280, 660}, {790, -230, 690}, {810, 0, 715}, {780, 230, 705}, {735, 340, 690}}, 38, sides);
        builder_.tube(CatmullRomSpline({{300, -200, 602}, {650, -200, 602}}).sample(tessellation_.tubeStep), 10,
                      tessellation_.hoseSides, true);                                        // fuel rail
    }

    void EngineBayGenerator::addExhaust()
    {
        const int sides = tessellation_.ductSides;
        for (int i = 0; i < 6; ++i)
        {
            const double x = 310.0 + 62.0 * i;
            hose({{x, 170, 540}, {x, 215, 532}, {x + 10, 248, 470}, {x + 20, 260, 425}}, 18, sides);
        }
        builder_.tube(CatmullRomSpline({{300, 260, 405}, {620, 260, 405}}).sample(tessellation_.tubeStep), 36, sides,
                      true);                                                                  // collector
        hose({{620, 260, 405}, {680, 270, 330}, {705, 240, 200}, {700, 190, 90}, {690, 180, 60}}, 30, sides);
        // Heat shield over the collector.
        builder_.surface(
            [](double u, double v) {
                const double angle = kPi * (0.1 + 0.8 * v);
                return V(290.0 + 340.0 * u, 260.0 + 50.0 * std::cos(angle), 405.0 + 50.0 * std::sin(angle));
            },
            static_cast<int>(std::ceil(340.0 / tessellation_.cellSize)), tessellation_.largeSegments / 8);
    }

    void EngineBayGenerator::addRadiator()
    {
        const double cell = tessellation_.cellSize;
        for (double z = 220.0; z <= 620.0; z += 10.0)
            builder_.alignedBox({832, -280, z - 1}, {868, 280, z + 1}, std::max(cell, 20.0));
        for (double z = 221.0; z + 9.0 <= 620.0; z += 10.0)
            builder_.zigzagStrip({832, -280, z}, V::UnitY(), V::UnitZ(), V::UnitX(), 560, 8, 36,
                                 tessellation_.finPitch);
        for (const double side : {-1.0, 1.0})
            builder_.alignedBox({828, side > 0 ? 280.0 : -310.0, 200}, {872, side > 0 ? 310.0 : -280.0, 640}, cell);
        builder_.alignedBox({828, -280, 620}, {872, 280, 640}, cell);
        builder_.alignedBox({828, -280, 200}, {872, 280, 220}, cell);
        builder_.revolve({850, 310, 600}, V::UnitY(), {{0, 0}, {16, 0}, {16, 25}, {0, 25}},
                         tessellation_.smallSegments);  // inlet neck
        builder_.revolve({850, 310, 260}, V::UnitY(), {{0, 0}, {16, 0}, {16, 25}, {0, 25}},
                         tessellation_.smallSegments);  // outlet neck
        builder_.revolve({850, 0, 640}, V::UnitZ(), {{0, 0}, {22, 0}, {22, 14}, {26, 14}, {26, 20}, {0, 20}},
                         tessellation_.smallSegments);  // filler cap
    }

    void EngineBayGenerator::addCondenser()
    {
        const double cell = tessellation_.cellSize;
        for (double z = 230.0; z <= 600.0; z += 12.0)
            builder_.alignedBox({890, -340, z - 1}, {906, 340, z + 1}, std::max(cell, 20.0));
        for (double z = 231.0; z + 11.0 <= 600.0; z += 12.0)
            builder_.zigzagStrip({890, -340, z}, V::UnitY(), V::UnitZ(), V::UnitX(), 680, 10, 16,
                                 1.5 * tessellation_.finPitch);
        for (const double side : {-1.0, 1.0})
            builder_.cylinder({898, side * 356.0, 220}, V::UnitZ(), 16, 390, tessellation_.largeSegments / 2);
        // Inlet boss high on the right header tank, pointing rearwards and inboard; the goal port stands
        // off its end.
        const V inward = -layout::goalDirection();
        const V bossRoot = layout::condenserBossEnd() - 24.0 * inward;
        builder_.revolve(bossRoot, inward, {{0, 0}, {12, 0}, {12, 24}, {0, 24}}, tessellation_.smallSegments);
        builder_.revolve(bossRoot, inward, {{0, 0}, {16, 0}, {16, 8}, {0, 8}}, 6);
        // Outlet (liquid line) boss lower on the same tank.
        builder_.revolve({890, -356, 300}, -V::UnitX(), {{0, 0}, {9, 0}, {9, 18}, {0, 18}},
                         tessellation_.smallSegments);
        for (const double side : {-1.0, 1.0})
            builder_.alignedBox({894, side > 0 ? 340.0 : -372.0, 200}, {902, side > 0 ? 372.0 : -340.0, 220}, cell);
    }

    void EngineBayGenerator::addFan()
    {
        const V hub(795, 0, 420);
        builder_.revolve(hub, V::UnitX(), {{0, 0}, {50, 0}, {50, 30}, {0, 30}}, tessellation_.largeSegments / 2);
        builder_.revolve(hub - V(25, 0, 0), V::UnitX(), {{0, 0}, {45, 0}, {45, 25}, {0, 25}},
                         tessellation_.largeSegments / 2);  // motor
        builder_.revolve({790, 0, 420}, V::UnitX(), {{250, 0}, {250, 40}}, tessellation_.largeSegments);  // shroud
        const double offset = random_.uniform(0.0, 2.0 * kPi);
        const int span = tessellation_.bladeCells, chord = std::max(2, tessellation_.bladeCells / 4);
        for (int blade = 0; blade < 7; ++blade)
        {
            const double centre = offset + blade * 2.0 * kPi / 7.0;
            builder_.surface(
                [&](double u, double v) {
                    const double r = 55.0 + 185.0 * u;
                    const double angle = centre + (v - 0.5) * (0.5 - 0.2 * u);
                    const double x = 810.0 + (v - 0.5) * 24.0 * (1.0 - 0.5 * u);
                    return V(x, r * std::cos(angle), 420.0 + r * std::sin(angle));
                },
                span, chord);
        }
        for (int strut = 0; strut < 4; ++strut)
        {
            const double angle = kPi / 4.0 + strut * kPi / 2.0;
            Eigen::Matrix3d axes;
            axes.col(0) = V::UnitX();
            axes.col(1) = V(0, std::cos(angle), std::sin(angle));
            axes.col(2) = axes.col(0).cross(axes.col(1));
            builder_.box(V(775, 0, 420) + 150.0 * axes.col(1), {3, 100, 8}, axes, tessellation_.cellSize);
        }
    }

    void EngineBayGenerator::addAncillaries()
    {
        const double cell = tessellation_.cellSize;
        const int small = tessellation_.smallSegments;
        builder_.alignedBox({30, 280, 220}, {190, 440, 420}, cell);  // battery
        builder_.cylinder({70, 320, 420}, V::UnitZ(), 9, 18, small);
        builder_.cylinder({150, 400, 420}, V::UnitZ(), 9, 18, small);
        builder_.alignedBox({650, 260, 480}, {820, 430, 650}, cell);  // air box
        builder_.alignedBox({60, -420, 300}, {200, -330, 420}, cell);  // engine control unit
        builder_.revolve({0, 300, 580}, V::UnitX(), {{0, 0}, {100, 0}, {105, 20}, {105, 140}, {95, 160}, {0, 160}},
                         tessellation_.largeSegments);                 // brake booster
        builder_.cylinder({160, 300, 580}, V::UnitX(), 28, 130, tessellation_.largeSegments / 2);  // master cylinder
        builder_.alignedBox({200, 270, 608}, {260, 330, 650}, cell);  // reservoir
    }

    void EngineBayGenerator::addFixedHoses()
    {
        const int sides = tessellation_.hoseSides;
        // AC suction line: compressor suction boss to the evaporator at the firewall.
        hose({{590, -290, 377}, {590, -290, 420}, {540, -300, 470}, {420, -305, 505}, {300, -310, 520},
              {140, -300, 560}, {5, -280, 600}},
             11, sides);
        // AC liquid line: condenser outlet to the expansion valve, low along the right side.
        hose({{872, -356, 300}, {820, -370, 290}, {600, -380, 260}, {400, -330, 250}, {250, -320, 250},
              {120, -300, 240}, {5, -290, 260}},
             6, sides);
        hose({{718, 100, 560}, {760, 150, 590}, {790, 220, 605}, {850, 300, 605}}, 18, sides);  // upper radiator
        hose({{850, 300, 250}, {800, 250, 215}, {740, 160, 215}, {705, 120, 240}}, 18, sides);  // lower radiator
        hose({{249, 40, 470}, {150, 60, 500}, {60, 80, 520}, {2, 100, 520}}, 10, sides);       // heater feed
        hose({{249, -60, 450}, {150, -80, 470}, {2, -120, 480}}, 10, sides);                   // heater return
        hose({{300, -200, 602}, {200, -230, 640}, {100, -250, 670}, {2, -260, 680}}, 5, sides); // fuel feed
        hose({{290, 300, 580}, {300, 320, 520}, {380, 330, 420}, {450, 380, 300}, {520, 420, 250}}, 3,
             sides);                                                                           // brake line
        hose({{718, -60, 580}, {740, -40, 640}, {700, 0, 690}, {600, 40, 690}}, 8, sides);     // breather
        static_assert(fixedHoseCount == 9, "the fixed hose list above holds nine hoses");
        // The steel coolant pipe that crosses between the two port rays (layout::coolantPipe).
        const layout::CoolantPipe pipe = layout::coolantPipe();
        builder_.tube({pipe.center - pipe.halfLength * pipe.axis, pipe.center + pipe.halfLength * pipe.axis}, pipe.radius,
                      tessellation_.hoseSides, true);
    }

    int EngineBayGenerator::hoseCount() const
    {
        return fixedHoseCount + randomHoses_;
    }

    Eigen::Vector3d EngineBayGenerator::pointOn(const MountPatch &patch)
    {
        const double u = random_.uniform(-1.0, 1.0), v = random_.uniform(-1.0, 1.0);
        return patch.center + u * patch.halfU + v * patch.halfV;
    }

    bool EngineBayGenerator::clearOfCorridor(const V &point, double extent) const
    {
        for (const std::vector<V> &path : corridorPaths_)
            for (std::size_t i = 1; i < path.size(); ++i)
                if (pointSegmentDistance(point, path[i - 1], path[i]) < layout::clutterKeepOut + extent)
                    return false;
        return true;
    }

    bool EngineBayGenerator::insideBounds(const V &point, double extent) const
    {
        const AxisAlignedBox bounds = layout::bounds();
        return (point.array() - extent >= bounds.min.array()).all() && (point.array() + extent <= bounds.max.array()).all();
    }

    bool EngineBayGenerator::insideSolid(const V &point, double radius) const
    {
        for (const AxisAlignedBox &solid : solids_)
            if (solid.distanceTo(point) < radius)
                return true;
        return false;
    }

    bool EngineBayGenerator::tryRandomHose()
    {
        const std::size_t from = random_.below(hosePatches_.size());
        std::size_t to = random_.below(hosePatches_.size() - 1);
        to += to >= from ? 1 : 0;
        const double radius = random_.uniform(3.0, 12.0);
        const MountPatch &a = hosePatches_[from], &b = hosePatches_[to];
        std::vector<V> controls{pointOn(a)};
        controls.push_back(controls.back() + random_.uniform(30.0, 80.0) * a.normal);
        const int middle = 1 + static_cast<int>(random_.below(2));
        for (int i = 0; i < middle; ++i)
        {
            V candidate = V::Zero();
            for (int draw = 0; draw < 20; ++draw)
            {
                candidate = {random_.uniform(40, 800), random_.uniform(-420, 420), random_.uniform(260, 740)};
                if (!insideSolid(candidate, radius + 10.0) && clearOfCorridor(candidate, radius))
                    break;
            }
            controls.push_back(candidate);
        }
        const V end = pointOn(b);
        controls.push_back(end + random_.uniform(30.0, 80.0) * b.normal);
        controls.push_back(end);

        std::vector<V> samples;
        try
        {
            samples = CatmullRomSpline(controls).sample(placementStep);
        }
        catch (const std::invalid_argument &)
        {
            return false;  // coincident control points: draw again
        }
        AxisAlignedBox inner = layout::bounds();
        inner.min.array() += radius + 20.0;  // room for spline overshoot between the check samples
        inner.max.array() -= radius + 20.0;
        double travelled = 0.0, total = 0.0;
        for (std::size_t i = 1; i < samples.size(); ++i)
            total += (samples[i] - samples[i - 1]).norm();
        for (std::size_t i = 0; i < samples.size(); ++i)
        {
            if (i > 0)
                travelled += (samples[i] - samples[i - 1]).norm();
            const bool nearEnd = travelled < 60.0 || total - travelled < 60.0;
            if (!inner.contains(samples[i]) || !clearOfCorridor(samples[i], radius) ||
                (!nearEnd && insideSolid(samples[i], radius)))
                return false;
        }
        hose(controls, radius, tessellation_.hoseSides);
        return true;
    }

    void EngineBayGenerator::addRandomHoses()
    {
        for (int hoseIndex = fixedHoseCount; hoseIndex < totalHoseCount; ++hoseIndex)
            for (int attempt = 0; attempt < hoseAttempts; ++attempt)
                if (tryRandomHose())
                {
                    ++randomHoses_;
                    break;
                }
    }

    void EngineBayGenerator::bolt(const V &seat, const V &normal, double headRadius)
    {
        ++bolts_;
        const V n = normal.normalized();
        builder_.revolve(seat, n, {{0, 0}, {1.25 * headRadius, 0}, {1.25 * headRadius, 1.5}, {0, 1.5}},
                         tessellation_.smallSegments);  // washer
        builder_.revolve(seat + 1.5 * n, n,
                         {{0, 0}, {headRadius, 0}, {headRadius, 0.7 * headRadius}, {0.8 * headRadius, 0.8 * headRadius},
                          {0, 0.8 * headRadius}},
                         6, random_.uniform(0.0, kPi / 3.0));  // hex head with a chamfer
    }

    void EngineBayGenerator::addBolts()
    {
        for (int attempt = 0; attempt < boltAttempts; ++attempt)
        {
            const MountPatch &patch = clutterPatches_[random_.below(clutterPatches_.size())];
            const V seat = pointOn(patch);
            const double headRadius = random_.uniform(5.0, 10.0);
            if (clearOfCorridor(seat, 2.0 * headRadius) && insideBounds(seat, 2.0 * headRadius))
                bolt(seat, patch.normal, headRadius);
        }
    }

    void EngineBayGenerator::addBrackets()
    {
        const double cell = tessellation_.cellSize;
        for (int attempt = 0; attempt < bracketAttempts; ++attempt)
        {
            const MountPatch &patch = clutterPatches_[random_.below(clutterPatches_.size())];
            const V seat = pointOn(patch);
            const double length = random_.uniform(30, 80), width = random_.uniform(20, 40),
                         height = random_.uniform(25, 70), thickness = random_.uniform(2.5, 4.0);
            const Eigen::Matrix3d axes = frameAround(patch.normal, random_.uniform(0.0, 2.0 * kPi));
            const double extent = std::max(length, height) + width;
            if (!clearOfCorridor(seat, extent) || !insideBounds(seat, extent))
                continue;
            ++brackets_;
            // Base plate on the surface, an upright leg at its far end and a bolt through the base.
            builder_.box(seat + 0.5 * thickness * axes.col(2), {0.5 * length, 0.5 * width, 0.5 * thickness}, axes, cell);
            const V legCenter = seat + (0.5 * length - 0.5 * thickness) * axes.col(0) + 0.5 * height * axes.col(2);
            builder_.box(legCenter, {0.5 * thickness, 0.5 * width, 0.5 * height}, axes, cell);
            bolt(seat - 0.25 * length * axes.col(0) + thickness * axes.col(2), axes.col(2), random_.uniform(4.0, 7.0));
        }
    }
}  // namespace flexroute::scenes
