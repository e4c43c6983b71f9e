// The baseline of the start-up benchmark (startup_bench.cpp): the smallest
// program a Box2D game is, one world with a ground box and a falling box
// stepped once, as a whole process. What `traction --help` and a one-tick
// `traction run` cost beyond it is traction's start-up.
#include <box2d/box2d.h>

#include <cstdio>

int main() {
    b2World world(b2Vec2(0.0f, -10.0f));
    b2BodyDef ground_def;
    b2Body* ground = world.CreateBody(&ground_def);
    b2PolygonShape ground_box;
    ground_box.SetAsBox(50.0f, 1.0f);
    ground->CreateFixture(&ground_box, 0.0f);
    b2BodyDef box_def;
    box_def.type = b2_dynamicBody;
    box_def.position.Set(0.0f, 4.0f);
    b2Body* box = world.CreateBody(&box_def);
    b2PolygonShape shape;
    shape.SetAsBox(1.0f, 1.0f);
    box->CreateFixture(&shape, 1.0f);
    world.Step(1.0f / 60.0f, 8, 3);
    std::printf("%.4f\n", static_cast<double>(box->GetPosition().y));
    return 0;
}
