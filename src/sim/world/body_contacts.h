#pragma once
// The contact report of one rigid body after a world step (sim/vehicle/body_contact.h), read from
// Bullet's persistent manifolds: the points the step's narrowphase found and the impulses its
// solver applied at them. Read only: Bullet's manifolds, bodies and solver are not touched, so
// the physics (and the golden hashes) are the same with or without it.

#include "sim/vehicle/body_contact.h"

class btCollisionDispatcher;
class btDispatcher;
class btRigidBody;

namespace redline {

/// `body`'s contacts in `dispatcher`'s manifolds after a step of `dt_s` (s).
[[nodiscard]] BodyContact bodyContactOf(btDispatcher& dispatcher, const btRigidBody& body, double dt_s);

}  // namespace redline
