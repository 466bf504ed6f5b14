def k_stay_asleep_unless_someone_near():
    """Checks every half second for a while and only wakes if someone is within 2.5 m."""
    for i in range(16):
        p = nearest_person()
        if p is not None and p.distance <= 2.5:
            set_light(color="white", brightness=0.6)
            tilt_head(angle=0.0, speed=0.5)
            look_at_person(person=p)
            return
        wait(seconds=0.5)
