// The view sphere's sampling (Fibonacci lattice and icosahedron over a zone of θ, φ), the
// look-at camera's axes (paper 000, Fig. 6) and the in-plane rolls of rendered templates. None of
// these cases renders: they need no X server.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <vtkCubeSource.h>
#include <vtkNew.h>
#include <functional>
#include <set>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <vector>
#include <vp/error.hpp>

#include "camera.hpp"
#include "view_cache.hpp"
#include "view_sphere.hpp"
#include "view_templates.hpp"

namespace vp::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
double rad(double degrees) { return degrees * kPi / 180; }

// The unit vector to (θ, φ), computed here rather than by the code under test.
Eigen::Vector3d direction(double theta, double phi) {
  return {std::cos(rad(phi)) * std::cos(rad(theta)), std::cos(rad(phi)) * std::sin(rad(theta)), std::sin(rad(phi))};
}

struct Spacing {
  double mean = 0, cv = 0, min = 0;
};

// Statistics of each point's angular distance to its nearest other point.
Spacing nearest_spacing(const std::vector<Eigen::Vector3d>& points) {
  std::vector<double> nearest;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = 1e9;
    for (std::size_t j = 0; j < points.size(); ++j) {
      if (i != j) best = std::min(best, std::acos(std::clamp(points[i].dot(points[j]), -1.0, 1.0)));
    }
    nearest.push_back(best);
  }
  Spacing s;
  s.mean = std::accumulate(nearest.begin(), nearest.end(), 0.0) / static_cast<double>(nearest.size());
  double var = 0;
  for (double d : nearest) var += (d - s.mean) * (d - s.mean);
  s.cv = std::sqrt(var / static_cast<double>(nearest.size())) / s.mean;
  s.min = *std::min_element(nearest.begin(), nearest.end());
  return s;
}

std::vector<Eigen::Vector3d> directions(const std::vector<Viewpoint>& views) {
  std::vector<Eigen::Vector3d> out;
  for (const Viewpoint& v : views) out.push_back(direction(v.theta, v.phi));
  return out;
}

// Uniformly random points on the zone: height z = sin φ and azimuth uniform (equal areas).
std::vector<Eigen::Vector3d> random_points(const SphereZone& z, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> height(std::sin(rad(z.phi_min)), std::sin(rad(z.phi_max)));
  std::uniform_real_distribution<double> azimuth(z.theta_min, z.theta_max);
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < n; ++i) out.push_back(direction(azimuth(rng), std::asin(height(rng)) * 180 / kPi));
  return out;
}

bool in_zone(const SphereZone& z, const Viewpoint& v) {
  const double eps = 1e-9;
  if (v.phi < z.phi_min - eps || v.phi > z.phi_max + eps) return false;
  if (z.theta_max - z.theta_min >= 360 || std::abs(v.phi) > 90 - 1e-6) return true;
  const double offset = std::fmod(std::fmod(v.theta - z.theta_min, 360.0) + 360.0, 360.0);
  return offset <= z.theta_max - z.theta_min + eps || offset >= 360 - eps;
}

std::string error_of(const SphereZone& z, int count, SphereSampling sampling) {
  try {
    (void)sample_sphere(z, count, sampling);
  } catch (const vp::Error& e) {
    return e.what();
  }
  return "";
}

// The Fibonacci lattice spaces its points evenly (low CV of nearest-neighbour spacing, no close
// pair) and clearly more evenly than uniformly random points on the same zone.
TEST(ViewSphere, FibonacciSpacingIsEvenAndBeatsRandomPoints) {
  const struct {
    SphereZone zone;
    int n;
  } cases[] = {{{0, 180, 30, 90}, 90}, {{0, 360, -90, 90}, 300}};
  for (const auto& c : cases) {
    const Spacing lattice = nearest_spacing(directions(sample_sphere(c.zone, c.n, SphereSampling::fibonacci)));
    EXPECT_LT(lattice.cv, 0.2) << "n = " << c.n;
    EXPECT_GT(lattice.min, 0.5 * lattice.mean) << "n = " << c.n;
    for (unsigned seed : {1u, 2u, 3u}) {
      const Spacing random = nearest_spacing(random_points(c.zone, c.n, seed));
      // Poisson points' nearest distances are Rayleigh-like (CV ≈ 0.52): far above the lattice's.
      EXPECT_GT(random.cv, 2 * lattice.cv) << "n = " << c.n << ", seed " << seed;
      EXPECT_LT(random.min, lattice.min) << "n = " << c.n << ", seed " << seed;
    }
  }
}

// Each elevation band holds its area's share of the points (area ∝ Δ sin φ, Archimedes), and each
// half of the azimuth range about half.
TEST(ViewSphere, FibonacciBandsHoldTheirAreaShare) {
  const SphereZone zone{0, 180, 30, 90};
  const int n = 90;
  const std::vector<Viewpoint> views = sample_sphere(zone, n, SphereSampling::fibonacci);
  const double bands[] = {30, 45, 60, 75, 90};
  for (int b = 0; b + 1 < 5; ++b) {
    const double share = (std::sin(rad(bands[b + 1])) - std::sin(rad(bands[b]))) / (1 - std::sin(rad(30)));
    const auto count = std::count_if(views.begin(), views.end(),
                                     [&](const Viewpoint& v) { return v.phi >= bands[b] && v.phi < bands[b + 1]; });
    EXPECT_NEAR(static_cast<double>(count), share * n, 1.5) << "band " << bands[b] << ".." << bands[b + 1];
  }
  const auto east = std::count_if(views.begin(), views.end(), [](const Viewpoint& v) { return v.theta < 90; });
  EXPECT_NEAR(static_cast<double>(east), n / 2.0, 0.05 * n);
}

// Every Fibonacci sample lies in its zone (also one across θ = 360°) and there are exactly n.
TEST(ViewSphere, FibonacciSamplesAreInTheZoneAndCounted) {
  for (const SphereZone& zone :
       {SphereZone{0, 180, 30, 90}, SphereZone{}, SphereZone{300, 420, -20, 10}, SphereZone{10, 10, 45, 45}}) {
    for (int n : {1, 7, 90}) {
      const std::vector<Viewpoint> views = sample_sphere(zone, n, SphereSampling::fibonacci);
      EXPECT_EQ(static_cast<int>(views.size()), n);
      for (const Viewpoint& v : views) {
        EXPECT_TRUE(in_zone(zone, v)) << v.theta << ", " << v.phi << " outside " << zone.theta_min << ".."
                                      << zone.theta_max << ", " << zone.phi_min << ".." << zone.phi_max;
        EXPECT_EQ(v.psi, 0);
      }
    }
  }
}

// The subdivided icosahedron has 10·4^s + 2 vertices on the whole sphere, all distinct unit
// directions; in a partial zone only those inside it.
TEST(ViewSphere, IcosahedralCountsAndZone) {
  const int expected[] = {12, 42, 162, 642};
  for (int s = 0; s <= 3; ++s) {
    const std::vector<Viewpoint> views = sample_sphere(SphereZone{}, s, SphereSampling::icosahedral);
    EXPECT_EQ(static_cast<int>(views.size()), expected[s]) << s << " subdivisions";
    EXPECT_GT(nearest_spacing(directions(views)).min, 1e-3) << "duplicate vertices at " << s << " subdivisions";
  }
  const SphereZone zone{0, 180, 30, 90};
  const std::vector<Viewpoint> part = sample_sphere(zone, 3, SphereSampling::icosahedral);
  EXPECT_GT(part.size(), 0u);
  EXPECT_LT(part.size(), 642u / 4);  // the zone is 1/8 of the sphere
  for (const Viewpoint& v : part) EXPECT_TRUE(in_zone(zone, v)) << v.theta << ", " << v.phi;
}

// An inverted or out-of-range zone is a vp::Error naming the parameter; so is a zone with no vertex.
TEST(ViewSphere, BadZonesThrowNamingTheParameter) {
  EXPECT_NE(error_of({0, 360, 60, 30}, 10, SphereSampling::fibonacci).find("phi_min"), std::string::npos);
  EXPECT_NE(error_of({0, 360, -95, 30}, 10, SphereSampling::fibonacci).find("phi_min"), std::string::npos);
  EXPECT_NE(error_of({200, 100, 0, 30}, 10, SphereSampling::fibonacci).find("theta"), std::string::npos);
  EXPECT_NE(error_of({0, 400, 0, 30}, 10, SphereSampling::fibonacci).find("theta"), std::string::npos);
  EXPECT_THROW((void)sample_sphere(SphereZone{}, 0, SphereSampling::fibonacci), vp::Error);
  // The base icosahedron's vertices sit at φ ∈ {0, ±31.7, ±58.3}: none in φ 10..11.
  EXPECT_THROW((void)sample_sphere(SphereZone{100, 101, 10, 11}, 0, SphereSampling::icosahedral), vp::Error);
}

// view_direction is the unit vector from the centre to the camera that look_at places.
TEST(ViewSphere, ViewDirectionPointsToTheLookAtCamera) {
  const Eigen::Vector3d centre(0.5, -1, 2);
  for (const Viewpoint v : {Viewpoint{0, 0, 0}, Viewpoint{123, 45, 0}, Viewpoint{300, -60, 30}, Viewpoint{7, 90, 0}}) {
    const Camera c = look_at(centre, v, 4, 100, 64, 64);
    EXPECT_NEAR((view_direction(v) - (c.centre() - centre) / 4).norm(), 0, 1e-12);
    EXPECT_NEAR(view_direction(v).norm(), 1, 1e-12);
  }
}

// look_at's R is a proper rotation; its z row points from the camera to the centre and its x row
// is perpendicular to the model's z axis (Fig. 6), with the model's up pointing up in the image (−y).
TEST(LookAt, AxesFollowTheFigureSixConvention) {
  const Eigen::Vector3d centre(1, 2, -3);
  for (double theta : {0.0, 37.0, 180.0, 359.0}) {
    for (double phi : {-60.0, 0.0, 30.0, 89.0, 90.0}) {
      const Camera c = look_at(centre, {theta, phi, 0}, 6, 500, 640, 480);
      EXPECT_NEAR((c.R * c.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
      EXPECT_NEAR(c.R.determinant(), 1, 1e-12);
      const Eigen::Vector3d forward = (centre - c.centre()).normalized();
      EXPECT_NEAR((c.R.row(2).transpose() - forward).norm(), 0, 1e-12) << theta << ", " << phi;
      EXPECT_NEAR(c.R.row(0).dot(Eigen::Vector3d::UnitZ()), 0, 1e-12) << theta << ", " << phi;
      if (phi < 89.5) {
        EXPECT_LT(c.R.row(1).dot(Eigen::Vector3d::UnitZ()), 0) << theta << ", " << phi;
      }
      // A roll turns about the optical axis: z row unchanged, still a proper rotation.
      const Camera rolled = look_at(centre, {theta, phi, 70}, 6, 500, 640, 480);
      EXPECT_NEAR((rolled.R.row(2) - c.R.row(2)).norm(), 0, 1e-12);
      EXPECT_NEAR(rolled.R.determinant(), 1, 1e-12);
    }
  }
}

std::array<double, 9> row_major(const Eigen::Matrix3d& R) {
  std::array<double, 9> out{};
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * r + c)] = R(r, c);
  }
  return out;
}

Eigen::Matrix3d matrix(const std::array<double, 9>& a) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = a[static_cast<std::size_t>(3 * r + c)];
  }
  return R;
}

LineTemplate one_segment_template(const std::string& name, cv::Point2f a, cv::Point2f b, const Eigen::Matrix3d& R0) {
  LineTemplate t;
  t.name = name;
  t.lines.size = cv::Size(200, 100);  // centre (100, 50)
  t.lines.segments = {LineSegment{a, b}};
  t.silhouette = {a, b};
  t.viewpoint = vp::Viewpoint{30, 40, 0, row_major(R0)};
  return t;
}

void expect_point(cv::Point2f got, cv::Point2f want, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, 1e-3) << what;
  EXPECT_NEAR(got.y, want.y, 1e-3) << what;
}

// A 90° roll turns pixel offsets about the centre as the camera's axes turn (x right, y down:
// (d, 0) → (0, d)); names, ψ and R_k = Rz(ψ_k)·R0 follow, in view-major order.
TEST(TemplateRoll, TurnsSegmentsAboutTheCentreAndComposesTheRotation) {
  const Eigen::Matrix3d R0 = look_at(Eigen::Vector3d::Zero(), {30, 40, 0}, 5, 100, 200, 100).R;
  const cv::Point2f centre(100, 50);
  const std::vector<LineTemplate> views = {
      one_segment_template("v0", centre + cv::Point2f(10, 0), centre + cv::Point2f(0, 30), R0),
      one_segment_template("v1", centre + cv::Point2f(-20, 5), centre + cv::Point2f(40, -15), R0)};
  const std::vector<LineTemplate> rolled = with_rolls(views, 4);
  ASSERT_EQ(rolled.size(), 8u);
  for (int v = 0; v < 2; ++v) {
    for (int k = 0; k < 4; ++k) {
      const LineTemplate& t = rolled[static_cast<std::size_t>(4 * v + k)];
      EXPECT_EQ(t.name, "v" + std::to_string(v) + "_r" + std::to_string(k));
      ASSERT_TRUE(t.viewpoint && t.viewpoint->rotation);
      EXPECT_NEAR(t.viewpoint->psi, 90.0 * k, 1e-9);
      const Eigen::Matrix3d Rk = Eigen::AngleAxisd(rad(90.0 * k), Eigen::Vector3d::UnitZ()).toRotationMatrix() * R0;
      EXPECT_NEAR((matrix(*t.viewpoint->rotation) - Rk).norm(), 0, 1e-12) << t.name;
      EXPECT_NEAR(t.lines.segments[0].length(), views[static_cast<std::size_t>(v)].lines.segments[0].length(), 1e-3);
    }
  }
  // (10, 0) → (0, 10) and (0, 30) → (−30, 0) about the centre; the silhouette turns alike.
  expect_point(rolled[1].lines.segments[0].a, centre + cv::Point2f(0, 10), "a at 90°");
  expect_point(rolled[1].lines.segments[0].b, centre + cv::Point2f(-30, 0), "b at 90°");
  expect_point(rolled[2].lines.segments[0].a, centre + cv::Point2f(-10, 0), "a at 180°");
  expect_point(rolled[1].silhouette[0], centre + cv::Point2f(0, 10), "silhouette at 90°");
  expect_point(rolled[0].lines.segments[0].a, views[0].lines.segments[0].a, "unrolled");
}

// A rolled template's segments are where look_at's rolled camera projects the same model points.
TEST(TemplateRoll, MatchesTheRolledCamerasProjection) {
  const Viewpoint v{75, 20, 0};
  const Camera upright = look_at(Eigen::Vector3d::Zero(), v, 5, 150, 200, 100);
  const Eigen::Vector3d X1(0.5, -0.3, 0.2), X2(-0.4, 0.6, -0.1);
  auto project = [](const Camera& c, const Eigen::Vector3d& X) {
    const Eigen::Vector3d p = c.K * (c.R * X + c.t);
    return cv::Point2f(static_cast<float>(p.x() / p.z()), static_cast<float>(p.y() / p.z()));
  };
  const std::vector<LineTemplate> rolled =
      with_rolls({one_segment_template("v", project(upright, X1), project(upright, X2), upright.R)}, 6);
  for (int k = 0; k < 6; ++k) {
    const Camera camera = look_at(Eigen::Vector3d::Zero(), {v.theta, v.phi, 60.0 * k}, 5, 150, 200, 100);
    const LineTemplate& t = rolled[static_cast<std::size_t>(k)];
    expect_point(t.lines.segments[0].a, project(camera, X1), "a, roll " + std::to_string(k));
    expect_point(t.lines.segments[0].b, project(camera, X2), "b, roll " + std::to_string(k));
    EXPECT_NEAR((matrix(*t.viewpoint->rotation) - camera.R).norm(), 0, 1e-12);
  }
}

// Fewer than one roll is a vp::Error.
TEST(TemplateRoll, RollsBelowOneThrow) {
  const std::vector<LineTemplate> views = {one_segment_template("v", {1, 2}, {3, 4}, Eigen::Matrix3d::Identity())};
  EXPECT_THROW((void)with_rolls(views, 0), vp::Error);
  EXPECT_THROW((void)with_rolls(views, -3), vp::Error);
  EXPECT_EQ(with_rolls(views, 1).size(), 1u);
}

}  // namespace
}  // namespace vp::render

namespace vp::render {
namespace {

// viewpoint_of inverts look_at's angles (both up axes, rolls included, away from the poles where θ
// is arbitrary), and rotation_camera puts the camera where look_at does.
TEST(ViewpointOf, InvertsLookAt) {
  ViewSphereSettings s;
  const Mesh cube = prepare_mesh(
      [] {
        vtkNew<vtkCubeSource> c;
        c->Update();
        return vtkSmartPointer<vtkPolyData>(c->GetOutput());
      }(),
      "cube");
  for (const UpAxis up : {UpAxis::z, UpAxis::y}) {
    s.up = up;
    for (const Viewpoint v : {Viewpoint{10, 20, 30}, Viewpoint{200, -45, 300}, Viewpoint{359, 80, 5}}) {
      const Camera c = view_camera(cube, v, s);
      const Viewpoint back = viewpoint_of(c.R, up);
      EXPECT_NEAR(back.theta, v.theta, 1e-6);
      EXPECT_NEAR(back.phi, v.phi, 1e-6);
      EXPECT_NEAR(back.psi, v.psi, 1e-6);
      EXPECT_LT((rotation_camera(cube, c.R, s).centre() - c.centre()).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace vp::render

namespace vp::render {
namespace {

// A view cache is used only when it is whole and holds the key; a truncated file, a count beyond
// Every setting that changes what is rendered changes the cache's key: a cache of views rendered
// otherwise is never taken for this sphere's (the decimation's limit once was not part of it).
TEST(ViewCache, EverySettingThatChangesTheViewsChangesTheFingerprint) {
  const ViewSphereSettings base;
  const std::vector<std::function<void(ViewSphereSettings&)>> changes = {
      [](ViewSphereSettings& s) { s.zone.theta_max = 180; },
      [](ViewSphereSettings& s) { s.zone.phi_min = 30; },
      [](ViewSphereSettings& s) { s.views = 91; },
      [](ViewSphereSettings& s) { s.sampling = SphereSampling::icosahedral; },
      [](ViewSphereSettings& s) { s.size = 201; },
      [](ViewSphereSettings& s) { s.distance = 7; },
      [](ViewSphereSettings& s) { s.focal = 300; },
      [](ViewSphereSettings& s) { s.fill = 0.7; },
      [](ViewSphereSettings& s) { s.up = UpAxis::y; },
      [](ViewSphereSettings& s) { s.max_triangles = 8000; },
      [](ViewSphereSettings& s) { s.style.crease_degrees = 40; },
      [](ViewSphereSettings& s) { s.style.depth_jump = 0.05; },
      [](ViewSphereSettings& s) { s.style.line_width = 2; },
      [](ViewSphereSettings& s) { s.fit.min_length = 4; },
      [](ViewSphereSettings& s) { s.fit.max_gap = 2; },
      [](ViewSphereSettings& s) { s.fit.tolerance = 2; },
      [](ViewSphereSettings& s) { s.look_size = 96; },
  };
  std::set<std::string> seen{base.fingerprint()};
  for (std::size_t k = 0; k < changes.size(); ++k) {
    ViewSphereSettings changed = base;
    changes[k](changed);
    EXPECT_TRUE(seen.insert(changed.fingerprint()).second) << "change " << k << " left the fingerprint as it was";
  }
  ViewSphereSettings rolled = base;
  rolled.rolls = 12;  // applied after loading: the same rendered views
  EXPECT_EQ(rolled.fingerprint(), base.fingerprint());
}

// what the file holds, a coordinate that is no number or a FIFO in its place is not, and reading
// it neither hangs nor allocates what the counts claim.
TEST(ViewCache, OnlyWholeFilesWithTheKeyAreUsed) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vp_view_cache_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::vector<LineTemplate> views(2);
  for (LineTemplate& t : views) {
    t.name = "v";
    t.lines.size = {20, 20};
    t.lines.segments = {{{1, 2}, {3, 4}}};
    t.silhouette = {{1, 1}, {5, 1}, {5, 5}};
    t.viewpoint = vp::Viewpoint{10, 20, 0, std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  }
  const std::filesystem::path file = dir / "a.views";
  write_view_cache(file, "key", {views, {}});
  std::string why;
  ASSERT_TRUE(read_view_cache(file, "key", &why).has_value()) << why;
  EXPECT_FALSE(read_view_cache(file, "other key", &why).has_value());

  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::filesystem::path bad = dir / "bad.views";
  for (std::size_t n = 0; n < bytes.size(); n += 5) {
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, n);
    EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value()) << "truncated at " << n;
  }
  // The views' count (after the magic, the key's length and the key) made huge.
  std::string huge = bytes;
  const std::size_t at = 8 + 4 + 3;
  huge[at] = huge[at + 1] = huge[at + 2] = static_cast<char>(0xff);
  std::ofstream(bad, std::ios::binary) << huge;
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());
  // A segment's first coordinate made NaN.
  std::string nan = bytes;
  const float not_a_number = std::nanf("");
  const std::size_t segment = nan.size() - 4 - (3 * 8 + 4) - (16 + 4) + 4;  // the last view's first segment
  std::memcpy(nan.data() + segment, &not_a_number, sizeof not_a_number);
  std::ofstream(bad, std::ios::binary) << nan;
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());

  // With looks: they come back as they were written (PNG is lossless); a truncated or corrupted
  // look, or fewer looks than views, is not used.
  std::vector<ViewLook> looks(2);
  for (std::size_t k = 0; k < looks.size(); ++k) {
    looks[k].theta = 10.0 * static_cast<double>(k);
    looks[k].phi = 20;
    looks[k].scale = 0.5;
    looks[k].colour = cv::Mat(10, 10, CV_8UC3, cv::Scalar(40, 90, 200 + static_cast<double>(k)));
    looks[k].mask = cv::Mat(10, 10, CV_8U, cv::Scalar(0));
    looks[k].mask(cv::Rect(2, 2, 5, 6)).setTo(255);
  }
  write_view_cache(file, "key", {views, looks});
  const std::optional<CachedViews> back = read_view_cache(file, "key", &why);
  ASSERT_TRUE(back.has_value()) << why;
  ASSERT_EQ(back->looks.size(), 2u);
  for (std::size_t k = 0; k < looks.size(); ++k) {
    EXPECT_EQ(back->looks[k].theta, looks[k].theta);
    EXPECT_EQ(back->looks[k].scale, 0.5);
    EXPECT_EQ(cv::norm(back->looks[k].colour, looks[k].colour, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(back->looks[k].mask, looks[k].mask, cv::NORM_INF), 0);
  }
  std::ifstream looked_in(file, std::ios::binary);
  const std::string looked((std::istreambuf_iterator<char>(looked_in)), {});
  for (std::size_t n = bytes.size() - 4; n < looked.size(); n += 7) {
    std::ofstream(bad, std::ios::binary) << looked.substr(0, n);
    EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value()) << "truncated at " << n;
  }
  std::string scrambled = looked;
  for (std::size_t i = looked.size() - 40; i < looked.size(); ++i)
    scrambled[i] = static_cast<char>(scrambled[i] ^ 0x5a);
  std::ofstream(bad, std::ios::binary) << scrambled;
  ::testing::internal::CaptureStderr();
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << "libpng's complaint about the damaged look reached stderr";
  write_view_cache(bad, "key", {views, {looks.front()}});
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());
  // The last look's PNG cut to nothing: refused unread.
  const std::size_t last_png = looked.rfind("\x89PNG");
  ASSERT_NE(last_png, std::string::npos);
  std::string empty_look = looked.substr(0, last_png - 4);
  empty_look.append(4, '\0');
  std::ofstream(bad, std::ios::binary) << empty_look;
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());
  // A sound PNG of another size than its view's times its scale: refused by its header.
  std::vector<ViewLook> wrong_size = looks;
  cv::resize(wrong_size[1].colour, wrong_size[1].colour, {30, 30});
  cv::resize(wrong_size[1].mask, wrong_size[1].mask, {30, 30});
  write_view_cache(bad, "key", {views, wrong_size});
  EXPECT_FALSE(read_view_cache(bad, "key", &why).has_value());
  const std::filesystem::path fifo = dir / "fifo.views";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(read_view_cache(fifo, "key", &why).has_value());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vp::render
