// cgal-sdf-segment IN.off K OUT.seg [LAMBDA]: CGAL's SDF segmentation of a triangle mesh into K clusters (CGAL's
// defaults otherwise: 25 rays in a 2π/3 cone, smoothing λ = LAMBDA, default 0.26; LAMBDA "auto" tries
// λ in {0.26, 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.35, 0.5} and keeps the first whose segment count is closest to
// K, since CGAL's count follows λ, not K), written in the benchmark's .seg format (line i = face i
// of the file). Prints the wall seconds of the SDF and segmentation steps. CGAL's segments are the connected parts
// of its K clusters, so there may be more than K of them.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Face = Mesh::Face_index;

int main(int argc, char** argv)
{
  if (argc != 4 && argc != 5)
  {
    std::cerr << "usage: cgal-sdf-segment IN.off CLUSTERS OUT.seg [SMOOTHING_LAMBDA]\n";
    return 2;
  }
  Mesh mesh;
  std::ifstream in(argv[1]);
  if (!in || !CGAL::IO::read_OFF(in, mesh) || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "cgal-sdf-segment: cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  const int clusters = std::atoi(argv[2]);
  const bool searchLambda = argc == 5 && std::string(argv[4]) == "auto";
  const double lambda = argc == 5 && !searchLambda ? std::atof(argv[4]) : 0.26;
  const auto start = std::chrono::steady_clock::now();
  auto sdf = mesh.add_property_map<Face, double>("f:sdf").first;
  CGAL::sdf_values(mesh, sdf);
  const auto afterSdf = std::chrono::steady_clock::now();
  auto segment = mesh.add_property_map<Face, std::size_t>("f:segment").first;
  std::size_t segments = CGAL::segmentation_from_sdf_values(mesh, sdf, segment, clusters, lambda);
  double chosen = lambda;
  if (searchLambda)
  {
    const auto distance = [clusters](std::size_t count) {
      return std::abs(static_cast<long long>(count) - static_cast<long long>(clusters));
    };
    for (const double candidate : { 0.2, 0.15, 0.1, 0.07, 0.05, 0.03, 0.35, 0.5 })
    {
      auto trial = mesh.add_property_map<Face, std::size_t>("f:trial").first;
      const std::size_t count = CGAL::segmentation_from_sdf_values(mesh, sdf, trial, clusters, candidate);
      if (distance(count) < distance(segments))
      {
        segments = count;
        chosen = candidate;
        for (const Face f : mesh.faces())
        {
          segment[f] = trial[f];
        }
      }
      mesh.remove_property_map(trial);
    }
  }
  const auto end = std::chrono::steady_clock::now();
  std::ofstream out(argv[3]);
  for (const Face f : mesh.faces()) // Surface_mesh keeps the file's face order
  {
    out << segment[f] << "\n";
  }
  std::cout << "faces " << mesh.number_of_faces() << " segments " << segments << " lambda " << chosen << " sdf_seconds "
            << std::chrono::duration<double>(afterSdf - start).count() << " segmentation_seconds "
            << std::chrono::duration<double>(end - afterSdf).count() << "\n";
  return out ? 0 : 1;
}
