def m_sad_friend_walks_off_head_hangs():
    """Watches them go for a moment, a dim blue light, and the head hangs to the end."""
    p = nearest_person()
    if p is not None:
        look_at_person(person=p)
    wait(seconds=2.0)
    set_light(color="blue", brightness=0.3)
    tilt_head(angle=0.4)
    wait(seconds=3.0)
