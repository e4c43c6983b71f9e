/* Example 6, in C (C99) against the C API (traction/traction.h, docs/c-api.md):
 * two AI cars race on the city; ten seconds in, the race is saved as bytes
 * (the world and both drivers), and a second world of the level restores
 * them and races on beside the first. Both must end at the same state hash,
 * tick for tick. A level that is not there gives a status and a message
 * that names it. Exit 0 when all of that holds.
 *
 *   example_c_race [LEVEL]   (default: city)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <traction/traction.h>

/* Prints the failing call's message and leaves. */
static void check(traction_status s, const char* what) {
    if (s == TRACTION_OK) return;
    fprintf(stderr, "%s: status %d: %s\n", what, (int)s, traction_last_error());
    exit(2);
}

/* One tick of a race: every driver decides, the world steps. */
static void tick(traction_world* w) {
    check(traction_world_drive(w), "drive");
    check(traction_world_step(w, 1), "step");
}

int main(int argc, char** argv) {
    const char* level = argc > 1 ? argv[1] : "city";
    traction_world_config config;
    memset(&config, 0, sizeof config);
    config.tick_hz = 60.0;
    config.neutral_saves = 1; /* saving never changes the run */
    config.race_laps = 1;

    traction_world* a = NULL;
    check(traction_world_create_with(level, &config, &a), "create");
    for (int i = 0; i < 2; ++i) {
        int car = 0;
        traction_driver* d = NULL;
        check(traction_world_add_car(a, "buggy", i, &car), "add car");
        check(traction_driver_create(a, car, 1.0, &d), "driver");
    }
    for (int t = 0; t < 600; ++t) tick(a);

    /* Save: the size first, then the bytes. */
    size_t size = 0;
    check(traction_world_save(a, NULL, 0, &size), "save size");
    unsigned char* bytes = malloc(size);
    if (!bytes) return 2;
    check(traction_world_save(a, bytes, size, &size), "save");

    /* A second world of the level, restored from the bytes: its cars and drivers come from them. */
    traction_world* b = NULL;
    check(traction_world_create_with(level, &config, &b), "create b");
    check(traction_world_restore(b, bytes, size), "restore");
    free(bytes);
    size_t cars = 0;
    check(traction_world_cars(b, NULL, 0, &cars), "cars");
    if (cars != 2) {
        fprintf(stderr, "restored %zu cars, not 2\n", cars);
        return 1;
    }

    int same = 1;
    for (int t = 0; t < 1200; ++t) {
        tick(a);
        tick(b);
        uint64_t ha = 0, hb = 0;
        check(traction_world_state_hash(a, &ha), "hash");
        check(traction_world_state_hash(b, &hb), "hash");
        if (ha != hb) {
            fprintf(stderr, "tick %d after the restore: %016llx against %016llx\n", t + 1, (unsigned long long)ha,
                    (unsigned long long)hb);
            same = 0;
            break;
        }
    }
    uint64_t hash = 0, ticks = 0;
    check(traction_world_state_hash(b, &hash), "hash");
    check(traction_world_tick(b, &ticks), "tick");

    traction_standing standings[2];
    size_t n = 0;
    check(traction_world_standings(b, standings, 2, &n), "standings");
    for (size_t k = 0; k < n; ++k)
        printf("%d. car %d: lap %d, %.0f m along, %.2f s behind\n", standings[k].position, standings[k].car,
               standings[k].laps + 1, standings[k].progress_m, standings[k].gap_to_leader_s);
    printf("%s after %llu ticks: state hash %016llx in both worlds\n", same ? "the same" : "NOT the same",
           (unsigned long long)ticks, (unsigned long long)hash);
    traction_world_destroy(a);
    traction_world_destroy(b);

    /* A level that is not there: a status, and a message that names it. */
    traction_world* none = NULL;
    const traction_status s = traction_world_create("atlantis", 60.0, &none);
    printf("a missing level: status %d (TRACTION_NOT_FOUND is %d): %s\n", (int)s, (int)TRACTION_NOT_FOUND,
           traction_last_error());
    if (s != TRACTION_NOT_FOUND || none != NULL || !strstr(traction_last_error(), "atlantis")) return 1;
    return same ? 0 : 1;
}
