def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def m_corridor_pupil_two_impatient_beeps():
    """Rolls a little closer, two beeps, waits for the pupil to step aside, and goes past."""
    move_forward(distance=0.6)
    play_sound(sound="beep")
    wait(seconds=0.5)
    play_sound(sound="beep")
    wait_until_aside()
    navigate_to(x=5.0, y=-0.4)
