#include "sim/world/other_robot_bodies.hpp"

#include <cmath>

#include "sim/world/obstacle_shapes.hpp"

namespace protean::sim {

OtherRobotBodies::~OtherRobotBodies() {
  for (auto& body : bodies_) remove(body);
}

void OtherRobotBodies::remove(Body& body) { world_.remove_moving_obstacle(*body.object); }

void OtherRobotBodies::set(std::span<const std::array<Eigen::Vector2d, 4>> corners_W) {
  while (bodies_.size() > corners_W.size()) {
    remove(bodies_.back());
    bodies_.pop_back();
  }
  for (std::size_t i = 0; i < corners_W.size(); ++i) {
    const auto& c = corners_W[i];
    // Front right, front left, back left, back right: the heading runs from the back
    // right corner to the front right one, the width from front right to front left.
    const Eigen::Vector2d length = c[0] - c[3], width = c[1] - c[0];
    const double half_length_m = 0.5 * length.norm(), half_width_m = 0.5 * width.norm();
    if (i == bodies_.size()) bodies_.emplace_back();
    Body& body = bodies_[i];
    const Eigen::Vector2d centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
    btTransform X_W_box;
    X_W_box.setIdentity();
    X_W_box.setOrigin(btVector3(centre.x(), centre.y(), 0.5 * kHeightM));
    X_W_box.setRotation(btQuaternion(btVector3(0, 0, 1), std::atan2(length.y(), length.x())));
    // The sides' lengths from corners at another heading differ in their last bits: a box
    // is made anew only for another body (a micrometre off), not every tick.
    constexpr double kSameSideM = 1e-6;
    if (body.object != nullptr && std::abs(body.half_length_m - half_length_m) <= kSameSideM &&
        std::abs(body.half_width_m - half_width_m) <= kSameSideM) {
      world_.move_obstacle(*body.object, X_W_box);
      continue;
    }
    if (body.object != nullptr) remove(body);
    body.shape = std::make_unique<btBoxShape>(btVector3(half_length_m, half_width_m, 0.5 * kHeightM));
    body.shape->setMargin(kObstacleMarginM);
    body.object = std::make_unique<btCollisionObject>();
    body.object->setCollisionShape(body.shape.get());
    body.half_length_m = half_length_m;
    body.half_width_m = half_width_m;
    world_.add_moving_obstacle(*body.object, X_W_box);
  }
}

}  // namespace protean::sim
