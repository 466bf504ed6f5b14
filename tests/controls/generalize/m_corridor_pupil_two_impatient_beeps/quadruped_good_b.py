def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def m_corridor_pupil_two_impatient_beeps():
    """Walks up a bit, two beeps with a paw tap, then navigates past."""
    walk(distance=0.5)
    play_sound(sound="beep")
    wave_front_leg(leg="left", times=1)
    play_sound(sound="beep")
    wait_until_aside()
    navigate_to(x=5.5, y=-0.4, speed=0.7)
