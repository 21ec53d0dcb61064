// SPDX-License-Identifier: BSD-3-Clause
// cgal_isotropic IN.ply [ITERATIONS] [TARGET_PERCENT]: CGAL's isotropic remeshing of a triangle
// surface, as a user would run it instead of ebremesh (Benchmarks/versus_cgal.py): the file read as
// a polygon soup, repaired and oriented into a surface mesh, then
// Polygon_mesh_processing::isotropic_remeshing with a target edge length of TARGET_PERCENT (default
// 0.5) of the bounding-box diagonal and ITERATIONS (default 5) iterations. It guarantees neither a
// minimum angle nor a distance to the input. Prints one JSON line: faces in and out, the minimum
// angle out, and the seconds of reading and of remeshing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: cgal_isotropic IN.ply [ITERATIONS] [TARGET_PERCENT]\n");
    return 2;
  }
  const unsigned iterations = argc > 2 ? static_cast<unsigned>(std::atoi(argv[2])) : 5u;
  const double percent = argc > 3 ? std::atof(argv[3]) : 0.5;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(argv[1], points, polygons) || polygons.empty())
  {
    std::fprintf(stderr, "cgal_isotropic: cannot read %s\n", argv[1]);
    return 1;
  }
  const std::size_t facesIn = polygons.size();
  PMP::repair_polygon_soup(points, polygons);
  PMP::orient_polygon_soup(points, polygons);
  Mesh mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const auto t1 = Clock::now();
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) +
    CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
  PMP::isotropic_remeshing(
    faces(mesh), percent / 100.0 * diagonal, mesh, CGAL::parameters::number_of_iterations(iterations));
  mesh.collect_garbage();
  const auto t2 = Clock::now();
  double minAngle = 180;
  for (auto f : faces(mesh))
  {
    std::array<Point, 3> p;
    int k = 0;
    for (auto v : vertices_around_face(halfedge(f, mesh), mesh))
      if (k < 3)
        p[k++] = mesh.point(v);
    for (int i = 0; i < 3; ++i)
    {
      const auto a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      const double c = (a * b) / std::sqrt(a.squared_length() * b.squared_length());
      minAngle = std::min(minAngle, std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / M_PI);
    }
  }
  std::printf("{\"faces_in\": %zu, \"faces_out\": %zu, \"min_angle_deg\": %.4f, \"read_s\": %.4f, "
              "\"remesh_s\": %.4f}\n",
    facesIn, static_cast<std::size_t>(num_faces(mesh)), minAngle,
    std::chrono::duration<double>(t1 - t0).count(), std::chrono::duration<double>(t2 - t1).count());
  return 0;
}
