// viewer.html opened in a real headless browser (Debian's chromium): the page reports no script
// error, and its screenshot is non-blank with component-coloured (saturated) pixels in the middle.
// Also the vertex-clustering decimation the viewer uses for big meshes.
#include <gtest/gtest.h>

#include <zlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unistd.h>

#include "result/ResultTestSupport.h"
#include "flexroute/result/SampledConfiguration.h"
#include "flexroute/outputs/ViewerPage.h"

using namespace flexroute;
namespace fs = std::filesystem;

namespace
{
    const char *kChromium = "/usr/bin/chromium";

    struct Image
    {
        std::uint32_t width{0}, height{0};
        std::vector<std::array<std::uint8_t, 3>> rgb;
    };

    std::uint32_t bigEndian(const std::string &b, std::size_t at)
    {
        return (std::uint32_t(std::uint8_t(b[at])) << 24) | (std::uint32_t(std::uint8_t(b[at + 1])) << 16) |
               (std::uint32_t(std::uint8_t(b[at + 2])) << 8) | std::uint32_t(std::uint8_t(b[at + 3]));
    }

    /** A minimal PNG decoder: 8-bit RGB or RGBA, not interlaced, all five filter types. */
    Image decodePng(const std::string &file)
    {
        if (file.size() < 8 || file.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0)
            throw std::runtime_error("not a PNG");
        Image image;
        int channels = 0;
        std::string idat;
        for (std::size_t at = 8; at + 8 <= file.size();)
        {
            const std::uint32_t length = bigEndian(file, at);
            const std::string type = file.substr(at + 4, 4);
            if (type == "IHDR")
            {
                image.width = bigEndian(file, at + 8);
                image.height = bigEndian(file, at + 12);
                const int depth = std::uint8_t(file[at + 16]), colour = std::uint8_t(file[at + 17]);
                if (depth != 8 || (colour != 2 && colour != 6) || file[at + 20] != 0)
                    throw std::runtime_error("unsupported PNG layout");
                channels = colour == 2 ? 3 : 4;
            }
            else if (type == "IDAT")
                idat += file.substr(at + 8, length);
            at += 12 + length;
        }
        const std::size_t stride = image.width * channels;
        std::vector<std::uint8_t> raw((stride + 1) * image.height);
        uLongf size = raw.size();
        if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef *>(idat.data()), idat.size()) != Z_OK ||
            size != raw.size())
            throw std::runtime_error("bad PNG data");
        std::vector<std::uint8_t> pixels(stride * image.height), previous(stride, 0);
        for (std::uint32_t y = 0; y < image.height; ++y)
        {
            const std::uint8_t filter = raw[y * (stride + 1)];
            std::uint8_t *row = &pixels[y * stride];
            const std::uint8_t *in = &raw[y * (stride + 1) + 1];
            for (std::size_t x = 0; x < stride; ++x)
            {
                const int a = x >= std::size_t(channels) ? row[x - channels] : 0, b = previous[x],
                          c = x >= std::size_t(channels) ? previous[x - channels] : 0;
                int predictor = 0;
                if (filter == 1)
                    predictor = a;
                else if (filter == 2)
                    predictor = b;
                else if (filter == 3)
                    predictor = (a + b) / 2;
                else if (filter == 4)
                {
                    const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                    predictor = pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
                }
                row[x] = static_cast<std::uint8_t>(in[x] + predictor);
            }
            std::copy(row, row + stride, previous.begin());
        }
        for (std::size_t i = 0; i < std::size_t(image.width) * image.height; ++i)
            image.rgb.push_back({pixels[i * channels], pixels[i * channels + 1], pixels[i * channels + 2]});
        return image;
    }

    std::string readFile(const fs::path &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }

    /** A closed box surface as a binary STL (12 triangles). */
    void writeBoxStl(const fs::path &path, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        std::vector<Eigen::Vector3d> c;
        for (int i = 0; i < 8; ++i)
            c.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
        const int faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
        std::string out(80, ' ');
        const std::uint32_t count = 12;
        out.append(reinterpret_cast<const char *>(&count), 4);
        for (const auto &f : faces)
        {
            float values[12] = {0, 0, 0};
            for (int v = 0; v < 3; ++v)
                for (int k = 0; k < 3; ++k)
                    values[3 + 3 * v + k] = static_cast<float>(c[f[v]][k]);
            out.append(reinterpret_cast<const char *>(values), sizeof values);
            out.append(2, '\0');
        }
        std::ofstream(path, std::ios::binary) << out;
    }

    int runChromium(const fs::path &profile, const std::string &arguments)
    {
        const std::string command = std::string("timeout 90 ") + kChromium +
                                    " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run"
                                    " --disable-background-networking --disable-component-update --disable-sync"
                                    " --enable-unsafe-swiftshader --use-angle=swiftshader --window-size=800,600"
                                    " --virtual-time-budget=3000 --user-data-dir=" +
                                    profile.string() + " " + arguments + " 2>/dev/null";
        return std::system(command.c_str());
    }
}  // namespace

TEST(Viewer, ClusteringRespectsTheBudgetAndStaysOnTheSurface)
{
    // A UV sphere of radius 50 with 200 x 100 quads (39,600 triangles after the pole fans).
    std::vector<Eigen::Vector3d> corners;
    const int nu = 200, nv = 100;
    auto point = [](int i, int j) {
        const double u = 2 * kPi * i / nu, v = kPi * j / nv;
        return Eigen::Vector3d(50 * std::sin(v) * std::cos(u), 50 * std::sin(v) * std::sin(u), 50 * std::cos(v));
    };
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j)
        {
            if (j > 0)
                corners.insert(corners.end(), {point(i, j), point(i + 1, j), point(i + 1, j + 1)});
            if (j + 1 < nv)
                corners.insert(corners.end(), {point(i, j), point(i + 1, j + 1), point(i, j + 1)});
        }
    const DecimatedMesh small = clusterTriangles(corners, 2000);
    EXPECT_LE(small.indices.size() / 3, 2000u);
    EXPECT_GE(small.indices.size() / 3, 500u);
    EXPECT_GT(small.cellSize, 0.0);
    for (std::size_t v = 0; v < small.positions.size(); v += 3)
    {
        const double r = Eigen::Vector3d(small.positions[v], small.positions[v + 1], small.positions[v + 2]).norm();
        ASSERT_LE(std::abs(r - 50.0), small.cellSize * std::sqrt(3.0)) << r;
    }
    // Within budget: only coincident vertices are welded (every triangle kept, shared vertices merged).
    const DecimatedMesh welded = clusterTriangles(corners, 1000000);
    EXPECT_EQ(welded.indices.size(), corners.size());
    EXPECT_EQ(welded.positions.size() / 3, std::size_t(nu * (nv - 1) + 2));
    EXPECT_EQ(welded.cellSize, 0.0);
    // Deterministic.
    EXPECT_EQ(clusterTriangles(corners, 2000).indices, small.indices);
}

TEST(Viewer, PageLoadsInHeadlessChromiumAndShowsTheComponent)
{
    ASSERT_TRUE(fs::exists(kChromium)) << "chromium is required for this test (Debian package chromium); "
                                          "it was not found at " << kChromium;
    const fs::path dir = fs::temp_directory_path() / ("flexroute-viewer-test-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir / "profile");
    writeBoxStl(dir / "block.stl", Eigen::Vector3d(20, 40, 60), Eigen::Vector3d(60, 80, 90));
    std::vector<ObstacleSpec> obstacles{{SphereSpec{Eigen::Vector3d(40, 60, 20), 10.0}, "obstacles[0].sphere"},
                                        {BoxSpec{Eigen::Vector3d(60, 20, 20), Eigen::Vector3d(10, 10, 30)}, "obstacles[1].box"},
                                        {CylinderSpec{Eigen::Vector3d(130, 50, 50), Eigen::Vector3d::UnitZ(), 5, 40}, "obstacles[2].cylinder"},
                                        {TorusSpec{Eigen::Vector3d(100, 100, 50), Eigen::Vector3d::UnitZ(), 12, 3}, "obstacles[3].torus"}};
    MeshSpec mesh;
    mesh.file = (dir / "block.stl").string();
    mesh.fileAsWritten = "block.stl";
    obstacles.push_back({mesh, "obstacles[4].mesh"});
    const Scenario scenario = test::threeBendScenario(obstacles);
    const auto world = World::build(scenario);
    RouteResult result = test::routeResult(test::threeBendRoute(), scenario, *world);
    ComponentResult &component = result.components.front();
    RefinedResult refined;  // a sagging copy of the nominal route
    refined.figures.length = component.nominal->length;
    refined.samples = component.nominal->samples;
    for (ConfigurationSample &sample : refined.samples)
        sample.position.z() -= 1.0;
    component.refined = refined;
    const std::string html = viewerHtml(scenario, *world, component.configurations());
    EXPECT_EQ(html.find("<script src"), std::string::npos);  // everything inlined
    std::ofstream(dir / "viewer.html", std::ios::binary) << html;

    const std::string url = "file://" + (dir / "viewer.html").string();
    ASSERT_EQ(runChromium(dir / "profile", "--dump-dom " + url + " > " + (dir / "dom.html").string()), 0);
    const std::string dom = readFile(dir / "dom.html");
    EXPECT_NE(dom.find("data-status=\"ok\""), std::string::npos) << dom.substr(0, 2000);
    EXPECT_NE(dom.find("<pre id=\"flexroute-errors\"></pre>"), std::string::npos) << "script errors reported";
    EXPECT_NE(dom.find("nominal: "), std::string::npos);

    fs::remove_all(dir / "profile");
    fs::create_directories(dir / "profile");
    ASSERT_EQ(runChromium(dir / "profile", "--screenshot=" + (dir / "shot.png").string() + " " + url), 0);
    const Image image = decodePng(readFile(dir / "shot.png"));
    ASSERT_EQ(image.width, 800u);
    ASSERT_EQ(image.height, 600u);
    std::set<std::uint32_t> colours;
    int saturated = 0;
    auto inPanel = [](std::uint32_t x, std::uint32_t y) {  // the info panel (top left) and the legend (bottom left)
        return (x < 300 && y < 270) || (x < 340 && y > 530);
    };
    for (std::uint32_t y = 0; y < image.height; ++y)
        for (std::uint32_t x = 0; x < image.width; ++x)
        {
            if (inPanel(x, y))
                continue;
            const auto &p = image.rgb[y * image.width + x];
            colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
            const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
            saturated += hi - lo > 90 ? 1 : 0;  // the clearance ramp; obstacles are grey, background dark grey
        }
    EXPECT_GT(colours.size(), 50u) << "screenshot looks blank";
    EXPECT_GT(saturated, 1500) << "no component-coloured pixels in the screenshot";
    if (!HasFailure())
        fs::remove_all(dir);
}
