def n_museum_lost_child_keep_a_metre():
    """Watches him come, then a slow gentle nod and a chime; no light at all."""
    p = wait_for_person(max_distance=2.5, timeout=10.0)
    if p is None:
        return
    look_at_person(person=p, speed=1.0)
    wait(seconds=1.0)
    tilt_head(angle=0.1, speed=0.6)
    tilt_head(angle=-0.25, speed=0.6)
    play_sound(sound="chime")
    p = nearest_person()
    if p is not None:
        look_at_person(person=p, speed=0.8)
    wait(seconds=2.0)
