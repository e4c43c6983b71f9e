/* traction's C API (C99): the game core for C, C#, Rust, Godot, Unity and
 * anything else that calls C, as one shared library, libtraction_c.so (the
 * CMake target traction::c; docs/c-api.md).
 *
 * Every call returns a traction_status: TRACTION_OK (0), or a code that says
 * what kind of failure, with traction_last_error() a message naming what
 * failed (the level that is missing, the car id that is not there, the field
 * of a file that is wrong), kept per thread until the next failing call.
 * No C++ exception crosses this API.
 *
 * Units are SI: metres, seconds, radians, newtons. Cars are named by the
 * World's car ids (1, 2, ...; never reused). Numbers a player reads
 * (positions, laps) count from 1 where they say so.
 *
 *   traction_world* w;
 *   if (traction_world_create("city", 60.0, &w) != TRACTION_OK) {
 *       fprintf(stderr, "%s\n", traction_last_error());
 *       return 1;
 *   }
 *   int car;
 *   traction_world_add_car(w, "buggy", 0, &car);
 *   traction_input in = {0};
 *   in.throttle = 1.0;
 *   traction_world_set_input(w, car, &in);
 *   traction_world_step(w, 60);
 *   traction_car_state s;
 *   traction_world_car_state(w, car, &s);
 *   traction_world_destroy(w);
 */
#ifndef TRACTION_H
#define TRACTION_H

#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#  if defined(TRACTION_C_BUILDING)
#    define TRACTION_API __declspec(dllexport)
#  else
#    define TRACTION_API __declspec(dllimport)
#  endif
#else
#  define TRACTION_API __attribute__((visibility("default")))
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- status and errors ---- */

typedef enum traction_status {
    TRACTION_OK = 0,
    TRACTION_INVALID_ARGUMENT = 1, /* a null pointer, a value out of its range, bytes that are not a state */
    TRACTION_NOT_FOUND = 2,        /* a level, vehicle or file that is not there; a car id the world has not */
    TRACTION_LOAD_ERROR = 3,       /* a level or vehicle file that does not load (the message names the field) */
    TRACTION_BUFFER_TOO_SMALL = 4, /* an output buffer shorter than what it must hold (the size is still given) */
    TRACTION_OUT_OF_MEMORY = 5,
    TRACTION_ERROR = 6             /* anything else (the message says what) */
} traction_status;

/* The message of the last failing call on this thread ("" before any); valid
 * until the next call on this thread that fails. */
TRACTION_API const char* traction_last_error(void);
/* "0.1.0": the library's version. */
TRACTION_API const char* traction_version(void);
/* Adds a folder to search for bundled levels and vehicles (after
 * $TRACTION_DATA_DIR and before the library's own <libdir>/../share/traction). */
TRACTION_API traction_status traction_add_data_dir(const char* dir);

/* ---- the world ---- */

typedef struct traction_world traction_world;

typedef struct traction_world_config {
    double tick_hz;     /* fixed ticks per second, [30, 2000]; 0: 60 */
    int neutral_saves;  /* 1: saving never changes the run (rollback, synctests); docs/embedding.md */
    int race_laps;      /* the race's laps, for the standings (a car that has done them is finished); 0: no end */
} traction_world_config;

/* A world of a level: a bundled name ("city") or a path to a level file. */
TRACTION_API traction_status traction_world_create(const char* level_name_or_path, double tick_hz,
                                                   traction_world** out);
TRACTION_API traction_status traction_world_create_with(const char* level_name_or_path,
                                                        const traction_world_config* config, traction_world** out);
/* Frees the world and its drivers (NULL: nothing). */
TRACTION_API traction_status traction_world_destroy(traction_world* world);

/* A car of a bundled vehicle ("buggy") or a vehicle file, at the level's spawn `spawn` (from 0). */
TRACTION_API traction_status traction_world_add_car(traction_world* world, const char* vehicle, int spawn, int* car);
/* The same at a pose of its own (m, rad). */
TRACTION_API traction_status traction_world_add_car_at(traction_world* world, const char* vehicle, double x,
                                                       double y, double heading_rad, int* car);
TRACTION_API traction_status traction_world_remove_car(traction_world* world, int car);
/* The cars' ids in the order added: `count` gets how many; `cars` (when not
 * NULL) gets up to `capacity` of them. */
TRACTION_API traction_status traction_world_cars(const traction_world* world, int* cars, size_t capacity,
                                                 size_t* count);

typedef struct traction_input {
    double throttle;   /* 0..1 */
    double brake;      /* 0..1 */
    double steer;      /* -1 (full left) .. 1 (full right) */
    double handbrake;  /* 0..1 */
    int reverse;       /* an automatic's selector: 1 reverse, 0 drive */
    int shift;         /* a manual's request this tick: +1 up, -1 down, 0 none */
} traction_input;

/* The input from the next tick on (values clamped to their ranges, NaN as 0). */
TRACTION_API traction_status traction_world_set_input(traction_world* world, int car, const traction_input* input);
/* Steps `ticks` fixed ticks (each: the world, then the standings). The
 * events read after it are those of its last tick. */
TRACTION_API traction_status traction_world_step(traction_world* world, int ticks);
TRACTION_API traction_status traction_world_tick(const traction_world* world, uint64_t* tick);

typedef struct traction_car_state {
    double x, y;             /* the centre of mass, m */
    double heading_rad;      /* 0 faces +x, counter-clockwise */
    double vx, vy;           /* m/s, world frame */
    double speed_mps;        /* forward speed, m/s (negative backing) */
    double yaw_rate;         /* rad/s, counter-clockwise */
    double steer_rad;        /* the front wheels' angle, rad */
    double engine_rpm;
    int gear;                /* -1 reverse, 0 neutral, 1.. forward */
    int laps;                /* laps completed */
    int next_checkpoint;     /* the checkpoint to cross next (its index in the level, from 0) */
    int position;            /* in the race, 1 = the leader */
    double progress_m;       /* along the race, m (laps x the lap plus this lap's way) */
    double gap_to_leader_s;  /* how long ago the leader was here, s */
    int finished;            /* 1: has done the race's laps */
    int wrong_way;           /* 1: going back along the track for a second */
    int off_track;           /* 1: all four wheels off the road's surfaces */
    int held;                /* 1: its state went non-finite; held until reset (docs/embedding.md) */
} traction_car_state;

TRACTION_API traction_status traction_world_car_state(const traction_world* world, int car,
                                                      traction_car_state* out);

/* ---- forces and resets ---- */

/* An impulse at the car's centre of mass now, N s. */
TRACTION_API traction_status traction_world_apply_impulse(traction_world* world, int car, double ix, double iy);
/* Puts the car down at a pose, at rest, the race going on (a respawn). */
TRACTION_API traction_status traction_world_respawn(traction_world* world, int car, double x, double y,
                                                    double heading_rad);
/* A car's collision filter (docs/embedding.md): a ghost is category 2, mask 0xFFFD. */
TRACTION_API traction_status traction_world_set_collision_filter(traction_world* world, int car, uint16_t category,
                                                                 uint16_t mask);

/* ---- the state: hash, save, restore ---- */

/* FNV-1a over everything that moves: equal runs give equal hashes. */
TRACTION_API traction_status traction_world_state_hash(const traction_world* world, uint64_t* hash);
/* The world's state as bytes, its AI drivers included (docs/state-format.md).
 * `size` gets their length; `buffer` (when not NULL) gets them if `capacity`
 * holds them (else TRACTION_BUFFER_TOO_SMALL, nothing written). Without
 * neutral_saves a save rebuilds the world's Box2D state, as World::saveState
 * does, so that this world and one restored from the bytes go on alike (and
 * a run that saves differs in the last bits from one that does not); with
 * neutral_saves saving changes nothing. */
TRACTION_API traction_status traction_world_save(traction_world* world, void* buffer, size_t capacity, size_t* size);
/* Back to saved bytes (of a world of the same level and config, in any
 * process), the drivers with it: drivers for the cars the bytes have them
 * for (traction_world_driver gives their handles). Refused bytes leave the
 * world as it was. */
TRACTION_API traction_status traction_world_restore(traction_world* world, const void* bytes, size_t size);

/* ---- events of the last tick ---- */

typedef enum traction_event_kind {
    TRACTION_EVENT_CHECKPOINT = 0,  /* a car crossed its next checkpoint */
    TRACTION_EVENT_LAP = 1,         /* ... the last: a lap */
    TRACTION_EVENT_HELD = 2,        /* a car went non-finite and is held */
    TRACTION_EVENT_PROP_HELD = 3,
    TRACTION_EVENT_CONTACT_BEGIN = 4,  /* two bodies came into touch */
    TRACTION_EVENT_CONTACT_END = 5,    /* ... and parted */
    TRACTION_EVENT_CONTACT_HIT = 6,    /* a touching pair closing fast (a crash sound) */
    TRACTION_EVENT_TRIGGER_ENTER = 7,  /* a car's centre came into a trigger */
    TRACTION_EVENT_TRIGGER_LEAVE = 8
} traction_event_kind;

typedef enum traction_body_kind {
    TRACTION_BODY_CAR = 0,
    TRACTION_BODY_WALL = 1,
    TRACTION_BODY_OBSTACLE = 2,
    TRACTION_BODY_PROP = 3
} traction_body_kind;

typedef struct traction_event {
    int kind;                /* traction_event_kind */
    uint64_t tick;           /* the tick it happened in */
    int car;                 /* the car (0 for a prop's; a contact's first body when it is a car) */
    int checkpoint;          /* checkpoint, lap: the checkpoint crossed */
    int laps;                /* checkpoint, lap: laps completed so far */
    int trigger;             /* trigger events: its index in the level's and the added triggers */
    int a_kind, b_kind;      /* contacts: the bodies (traction_body_kind) ... */
    uint32_t a_id, b_id;     /* ... and their ids (a car's id, a wall's index, ...) */
    double x, y;             /* contacts but ends: where, m */
    double nx, ny;           /* contacts but ends: the normal, from a to b */
    double approach_speed_mps; /* begins and hits: the closing speed */
    double impulse_ns;       /* begins and hits: the solver's normal impulse in the tick */
} traction_event;

/* The last tick's events: checkpoints and laps, held cars, contacts begun,
 * ended and hit, triggers entered and left, in that order. `count` gets how
 * many; `events` (when not NULL) gets them if `capacity` holds them (else
 * TRACTION_BUFFER_TOO_SMALL, nothing written). */
TRACTION_API traction_status traction_world_events(const traction_world* world, traction_event* events,
                                                   size_t capacity, size_t* count);

/* ---- standings ---- */

typedef struct traction_standing {
    int car;
    int position;            /* 1 = the leader */
    int laps;
    int next_checkpoint;
    int finished;
    double progress_m;
    double gap_to_leader_s;
    double gap_to_ahead_s;
    int wrong_way;
    int off_track;
} traction_standing;

/* The race's standings after the last tick, the leader first (as
 * traction_world_events fills its buffer). */
TRACTION_API traction_status traction_world_standings(const traction_world* world, traction_standing* standings,
                                                      size_t capacity, size_t* count);
/* The point of the track nearest (x, y) and the heading along it: where a
 * respawned car goes (TRACTION_NOT_FOUND when the level has no track). */
TRACTION_API traction_status traction_world_nearest_on_track(const traction_world* world, double x, double y,
                                                             double* track_x, double* track_y, double* heading_rad);

/* ---- AI drivers ---- */

typedef struct traction_driver traction_driver;

/* An AI driver for the car (skill 0..1), on the level's racing line for its
 * vehicle (computed once a vehicle, about 0.1 s). Owned by the world: freed
 * with it, or by traction_driver_destroy. */
TRACTION_API traction_status traction_driver_create(traction_world* world, int car, double skill,
                                                    traction_driver** out);
/* The driver's controls for the coming tick, set as its car's input. */
TRACTION_API traction_status traction_driver_drive(traction_driver* driver);
/* Every driver of the world drives (in the order made). */
TRACTION_API traction_status traction_world_drive(traction_world* world);
/* The driver's own state as bytes (what traction_world_save carries for it),
 * as traction_world_save fills its buffer. */
TRACTION_API traction_status traction_driver_save(const traction_driver* driver, void* buffer, size_t capacity,
                                                  size_t* size);
/* A driver for the car from a driver's saved bytes, as that one was. */
TRACTION_API traction_status traction_driver_restore(traction_world* world, int car, const void* state, size_t size,
                                                     traction_driver** out);
/* The driver of a car (after traction_world_restore), or TRACTION_NOT_FOUND. */
TRACTION_API traction_status traction_world_driver(traction_world* world, int car, traction_driver** out);
/* The car it drives. */
TRACTION_API traction_status traction_driver_car(const traction_driver* driver, int* car);
/* Takes the driver away from its car and frees it (NULL: nothing). */
TRACTION_API traction_status traction_driver_destroy(traction_driver* driver);

#ifdef __cplusplus
}
#endif

#endif /* TRACTION_H */
