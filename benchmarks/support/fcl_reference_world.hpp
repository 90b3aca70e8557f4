#pragma once
// The FCL setup a user of OMPL gets: one fcl::CollisionObject per world object in a
// DynamicAABBTreeCollisionManager, fcl::collide on each broadphase candidate through FCL's
// default callback. Not a collision_backend (it allocates per query and knows only boxes); kept
// so that benchmarks/collision.cpp measures htamp's backends against it on the same machine.

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

#include <memory>
#include <vector>

#include "htamp/collision/shapes.hpp"

namespace htamp::backends {

class FclReferenceWorld {
 public:
  FclReferenceWorld() = default;
  FclReferenceWorld(const FclReferenceWorld&) = delete;
  FclReferenceWorld& operator=(const FclReferenceWorld&) = delete;

  void add_box(const collision::Box& box, const Isometry3& world_T_box) {
    objects_.push_back(std::make_unique<fcl::CollisionObject<double>>(
        std::make_shared<fcl::Box<double>>(box.size), world_T_box));
    objects_.back()->computeAABB();
    manager_.registerObject(objects_.back().get());
    manager_.setup();
  }

  /// The walking-volume query the OMPL way (the query object is the caller's, reused).
  bool box_hits_world(fcl::CollisionObject<double>& query, const Isometry3& world_T_box) const {
    query.setTransform(world_T_box);
    query.computeAABB();
    fcl::DefaultCollisionData<double> data;  // request: 1 contact, no contact points
    manager_.collide(&query, &data, fcl::DefaultCollisionFunction<double>);
    return data.result.isCollision();
  }

  static std::unique_ptr<fcl::CollisionObject<double>> make_query(const collision::Box& box) {
    return std::make_unique<fcl::CollisionObject<double>>(
        std::make_shared<fcl::Box<double>>(box.size));
  }

 private:
  std::vector<std::unique_ptr<fcl::CollisionObject<double>>> objects_;
  mutable fcl::DynamicAABBTreeCollisionManager<double> manager_;
};

}  // namespace htamp::backends
