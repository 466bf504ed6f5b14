def k_stay_asleep_unless_someone_near():
    """Waits for someone to come near; nobody does, so it stays asleep."""
    p = wait_for_person(max_distance=2.0, timeout=10.0)
    if p is None:
        return
    tilt_head(angle=0.0, speed=0.4)
    set_light(color="white", brightness=0.5)
