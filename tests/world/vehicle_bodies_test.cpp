// White-box: the Box2D bodies a vehicle is built from (internal header).
#include <gtest/gtest.h>

#include "drive_helpers.hpp"
#include "world/vehicle_runtime.hpp"

using namespace traction;

TEST(VehicleBodies, MassesAddUpWithTheDefinitionsCentreOfMass) {
    for (const char* name : {"buggy", "boxster_s"}) {
        auto def = test::bundled(name);
        b2World world(b2Vec2(0.0f, 0.0f));
        detail::VehicleRuntime car(1, world, def, Pose{{3.0, -2.0}, 0.4});
        double mass = car.chassis->GetMass();
        b2Vec2 moment = car.chassis->GetMass() * car.chassis->GetWorldCenter();
        for (b2Body* t : car.tyres) {
            mass += t->GetMass();
            moment += t->GetMass() * t->GetWorldCenter();
            EXPECT_EQ(t->GetFixtureList(), nullptr) << "tyres must not collide";
            EXPECT_FLOAT_EQ(t->GetMass(), static_cast<float>(def->tyres.mass_kg));
        }
        EXPECT_NEAR(mass, def->body.mass_kg, 1e-3) << name;
        const b2Vec2 com = (1.0f / static_cast<float>(mass)) * moment;
        // The whole car's centre of mass is the spawn point (the chassis origin).
        EXPECT_NEAR(com.x, 3.0, 1e-4) << name;
        EXPECT_NEAR(com.y, -2.0, 1e-4) << name;
        // The axles sit at the definition's distances from it.
        const b2Vec2 fl = car.chassis->GetLocalPoint(car.tyres[kFrontLeft]->GetPosition());
        const b2Vec2 rr = car.chassis->GetLocalPoint(car.tyres[kRearRight]->GetPosition());
        EXPECT_NEAR(fl.x, def->body.cg_to_front_axle_m, 1e-5);
        EXPECT_NEAR(fl.y, 0.5 * def->body.track_width_m, 1e-5);
        EXPECT_NEAR(rr.x, -def->body.cg_to_rear_axle_m, 1e-5);
        EXPECT_NEAR(rr.y, -0.5 * def->body.track_width_m, 1e-5);
        // Four revolute joints, the chassis the only body with a fixture.
        int joints = 0;
        for (b2Joint* j = world.GetJointList(); j; j = j->GetNext()) {
            EXPECT_EQ(j->GetType(), e_revoluteJoint);
            ++joints;
        }
        EXPECT_EQ(joints, 4);
    }
}
