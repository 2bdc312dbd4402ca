#include "liosam/pipeline/lio_sam_system.hpp"

namespace liosam::pipeline {

LioSamSystem::LioSamSystem(const Config& config) : config_(config), odometry_(config) {}

}  // namespace liosam::pipeline
