# Level sources, added to traction_core (owned by the levels work).
