def wait_until_stopped(near: float = 2.5, timeout: float = 15.0):
    """Wait until the person has come near and stopped walking; return them or None."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= near and not p.walking:
            return p
        wait(seconds=0.1)
    return None


def d_lost_visitor_with_map():
    """Face them, cock the body in a questioning pose with a confused sound and cyan LEDs ('can I help?')."""
    p = wait_until_stopped(near=2.5, timeout=15.0)
    if p is None:
        return
    face_person(person=p, speed=1.0)
    set_leds(color="cyan", pattern="solid", brightness=0.6, duration=3.0)
    play_sound(sound="confused")
    set_body_pose(roll=0.2, speed_scale=0.6)
    wait(seconds=1.5)
    stand(speed_scale=0.6)
