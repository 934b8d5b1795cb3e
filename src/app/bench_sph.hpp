#pragma once
#include <vector>
#include <string>

namespace crater::app {

// `crater bench sph`: particle-steps per second per core of an elastic SPH cube.
int bench_sph(const std::vector<std::string>& args);

}  // namespace crater::app
