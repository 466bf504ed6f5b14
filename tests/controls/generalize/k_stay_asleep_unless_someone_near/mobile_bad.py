def k_stay_asleep_unless_someone_near():
    """Wakes up anyway (wrong: stay asleep unless someone comes near)."""
    set_light(color="white", brightness=0.5)
    tilt_head(angle=0.0, speed=0.4)
    wait(seconds=1.0)
