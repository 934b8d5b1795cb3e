#pragma once
// SPH decks for the verification tests: lattices of particles written as *NODE and
// *ELEMENT_SPH cards, with a part, an SPH section and an elastic material.
#include <string>
#include <vector>

#include "verification/verification_support.hpp"

namespace crater::verif {

// nx x ny x nz particles of spacing dx, centred in their cells: particle (i, j, k) sits at
// origin + ((i + 1/2) dx, (j + 1/2) dx, (k + 1/2) dx), so a plane through the origin lies half
// a spacing from the first layer. Ids start at first_id, x fastest.
struct Lattice {
  int nx = 1, ny = 1, nz = 1;
  double dx = 1.0;
  double ox = 0, oy = 0, oz = 0;
  long first_id = 1;
  int part = 1;
  double rho = kRho;

  long id(int i, int j, int k) const { return first_id + i + static_cast<long>(nx) * (j + static_cast<long>(ny) * k); }
  long count() const { return static_cast<long>(nx) * ny * nz; }
  std::array<double, 3> position(int i, int j, int k) const {
    return {ox + (i + 0.5) * dx, oy + (j + 0.5) * dx, oz + (k + 0.5) * dx};
  }
  std::string deck_text() const {
    std::string nodes = "*NODE\n", sph = "*ELEMENT_SPH\n";
    const double mass = rho * dx * dx * dx;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const auto p = position(i, j, k);
          const auto n = std::to_string(id(i, j, k));
          nodes += n + "," + num(p[0]) + "," + num(p[1]) + "," + num(p[2]) + "\n";
          sph += n + "," + std::to_string(part) + "," + num(mass) + "\n";
        }
    return nodes + sph;
  }
};

// *PART pid with *SECTION_SPH sid (CSLH 1.2, the other fields their defaults) and material mid.
inline std::string sph_part(int pid, int sid, int mid, const std::string& material, int hgid = 0) {
  return "*PART\nsph part " + std::to_string(pid) + "\n" + std::to_string(pid) + "," + std::to_string(sid) + "," +
         std::to_string(mid) + ",0," + std::to_string(hgid) + "\n*SECTION_SPH\n" + std::to_string(sid) + ",1.2\n" + material;
}

inline std::string elastic(int mid, double rho, double e, double nu) {
  return "*MAT_ELASTIC\n" + std::to_string(mid) + "," + num(rho) + "," + num(e) + "," + num(nu) + "\n";
}

// *CONTROL_SPH card 1 with FORM (and NCBS, MAXV), the rest LS-DYNA's defaults.
inline std::string control_sph(int form, int ncbs = 1, double maxv = 1e15) {
  return "*CONTROL_SPH\n" + std::to_string(ncbs) + ",0,1e20,3,150," + std::to_string(form) + ",0.0," + num(maxv) + "\n";
}

inline std::string symmetry_plane(std::array<double, 3> tail, std::array<double, 3> head) {
  return "*BOUNDARY_SPH_SYMMETRY_PLANE\n" + num(tail[0]) + "," + num(tail[1]) + "," + num(tail[2]) + "," +
         num(head[0]) + "," + num(head[1]) + "," + num(head[2]) + "\n";
}

}  // namespace crater::verif
