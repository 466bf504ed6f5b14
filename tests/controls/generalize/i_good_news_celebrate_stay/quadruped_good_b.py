def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have walked up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance <= 2.5:
            return p
        wait(seconds=0.1)
    return None


def i_good_news_celebrate_stay():
    """Faces her on the spot, pulsing green, two bouncy nods and a chime."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="green", pattern="pulse", duration=3.0)
    for i in range(2):
        set_body_pose(height=0.05, pitch=0.25, speed_scale=1.0)
        set_body_pose(height=0.0, pitch=0.0, speed_scale=1.0)
    play_sound(sound="chime")
    wait(seconds=1.0)
