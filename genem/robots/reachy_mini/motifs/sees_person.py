def sees_person(max_distance: float = 3.0, ahead_only: bool = False):
    """Whether someone is there right now (a condition for the next steps): a person within max_distance, and with
    ahead_only, standing in front (within 40 degrees of straight ahead). It looks; it does not move.

    max_distance: 0.5..8.0 m
    """
    for p in get_people():
        if p.distance <= max_distance and (not ahead_only or abs(p.bearing) <= 0.7):
            return True
    return False
