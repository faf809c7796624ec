// cga_demo: a small tour of the algebra core that checks what it prints.
//
//   cga_demo [--out DIR]
//
// Intersects spheres, planes and lines, moves them with motors, interpolates
// a motor through log/exp, and writes a summary (demo_summary.txt) and the
// interpolated path (motor_path.csv) to DIR (default: the current folder).
// Each printed result is compared with the analytic answer; the program exits
// non-zero if any differs by more than 1e-9.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "horopter/cga.hpp"
#include "horopter/detail/atomic_file.hpp"
#include "horopter/detail/program_main.hpp"

using namespace horopter::cga;

namespace {
int failures = 0;
std::ostringstream report;

void check(const std::string& what, double got, double want) {
  const bool ok = std::fabs(got - want) <= 1e-9 * std::fmax(1.0, std::fabs(want));
  report << (ok ? "  ok   " : "  FAIL ") << what << ": " << got << " (analytic " << want << ")\n";
  if (!ok) ++failures;
}

// Writes text to path through a temporary file and a rename (no partial output).
void write_atomically(const std::filesystem::path& path, const std::string& text) {
  horopter::detail::write_stream_atomically(path, [&](std::ostream& f) { f << text; });
}
}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path out = ".";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: cga_demo [--out DIR]\n";
      return 0;
    } else {
      std::cerr << "cga_demo: unknown argument '" << a << "' (try --help)\n";
      return 2;
    }
  }
  return horopter::detail::guarded_main("cga_demo", [&]() -> int {
    std::filesystem::create_directories(out);

    report << "1. Two spheres meet in a circle (IPNS s1^s2, Table 1)\n";
    const auto s1 = sphere(Vec3d{0, 0, 0}, 2.0), s2 = sphere(Vec3d{3, 0, 0}, 2.0);
    const auto circle_or_none = meet(s1, s2);  // std::nullopt only for concentric spheres
    if (!circle_or_none) throw std::runtime_error("the two spheres are concentric");
    const Circle<double>& circle = *circle_or_none;
    report << "   s1 = " << s1 << "\n";
    check("circle centre x", circle.centre().x, 1.5);
    check("circle radius", circle.radius(), std::sqrt(4.0 - 2.25));
    check("circle normal x (from the first centre to the second)", circle.normal().x, 1.0);

    report << "2. A plane cuts a sphere; a line pierces it\n";
    const auto z = meet(plane(Vec3d{0, 0, 1}, 1.0), s1);
    check("plane-sphere circle radius", z.radius(), std::sqrt(3.0));
    const auto pts = meet(line(Vec3d{0, 0, 0}, Vec3d{1, 1, 0}), s1).points();
    check("line-sphere point distance", pts ? norm(pts->first.euclidean()) : -1.0, 2.0);
    const auto miss = meet(line(Vec3d{0, 0, 5}, Vec3d{1, 0, 0}), s1).points();
    report << "   a line 5 above the sphere: " << (miss ? "real points (wrong)" : "imaginary point pair (right)") << "\n";
    if (miss) ++failures;

    report << "3. Two planes meet in a line, the line meets a third plane in a point\n";
    const auto l = meet(plane(Vec3d{1, 0, 0}, 1.0), plane(Vec3d{0, 1, 0}, 2.0));  // nullopt if parallel
    const auto fp = l ? meet(*l, plane(Vec3d{0, 0, 1}, 3.0)) : std::nullopt;
    if (!fp) throw std::runtime_error("the planes have no common point");
    check("line direction z (n1 x n2)", l->direction().z, 1.0);
    check("flat point x", fp->euclidean().x, 1.0);
    check("flat point y", fp->euclidean().y, 2.0);
    check("flat point z", fp->euclidean().z, 3.0);

    report << "4. A motor (screw) moves the sphere and the circle\n";
    const Motor<double> m(rotor(Vec3d{0, 0, 1}, std::numbers::pi / 2), Vec3d{0, 0, 1});
    report << "   M = " << m << "\n";
    const auto moved = apply(m, circle);
    check("moved circle centre y", moved.centre().y, 1.5);
    check("moved circle centre z", moved.centre().z, 1.0);
    check("moved circle radius", moved.radius(), circle.radius());

    report << "5. Inversion in the unit sphere sends r to 1/r\n";
    const auto q = invert(sphere(Vec3d{0, 0, 0}, 1.0), point(4.0, 0.0, 0.0));  // nullopt for the centre
    check("inverted x", q ? q->euclidean().x : -1.0, 0.25);
    const Sphere<double> bent = invert(sphere(Vec3d{0, 0, 0}, 1.0), plane(Vec3d{0, 0, 1}, 2.0));
    check("the plane z = 2 inverted: a sphere of radius", bent.radius(), 0.25);

    report << "6. Motor interpolation through log/exp (written to motor_path.csv)\n";
    const Motor<double> m0;  // identity
    const Motor<double> m1(rotor(Vec3d{0, 0, 1}, std::numbers::pi), Vec3d{0, 0, 2});
    std::ostringstream csv;
    csv << "alpha,x,y,z\n";
    for (int k = 0; k <= 20; ++k) {
      const double a = k / 20.0;
      const Vec3d p = interpolate(m0, m1, a).transform(Vec3d{1, 0, 0});
      csv << a << "," << p.x << "," << p.y << "," << p.z << "\n";
      if (k == 10) {
        check("helix midpoint x", p.x, 0.0);
        check("helix midpoint y", p.y, 1.0);
        check("helix midpoint z", p.z, 1.0);
      }
    }
    // exp(log(M)) = ±M, the same motion (log takes the shortest twist, for M and -M alike)
    const Motor<double> back = exp(log(m1));
    check("exp(log(M1)) moves (1,0,0) like M1", norm(back.transform(Vec3d{1, 0, 0}) - m1.transform(Vec3d{1, 0, 0})), 0.0);
    const Motor<double> minus_m1(-static_cast<const Motor<double>::Base&>(m1));
    check("log(-M1) = log(M1)", norm(log(minus_m1).omega - log(m1).omega) + norm(log(minus_m1).rho - log(m1).rho), 0.0);

    report << (failures == 0 ? "all results agree with the analytic answers\n" : "SOME RESULTS DISAGREE\n");
    write_atomically(out / "motor_path.csv", csv.str());
    write_atomically(out / "demo_summary.txt", report.str());
    std::cout << report.str();
    std::cout << "wrote " << (out / "demo_summary.txt").string() << " and " << (out / "motor_path.csv").string() << "\n";
    return failures == 0 ? 0 : 1;
  });
}
