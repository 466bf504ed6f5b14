def wait_until_aside(timeout: float = 10.0):
    """Wait until the person has stepped to the side and stopped there."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is None or (abs(p.y) > 0.6 and not p.walking):
            return
        wait(seconds=0.1)


def m_corridor_pupil_two_impatient_beeps():
    """Two quick beeps from where it stands with an orange glow, then past them once they are out of the way."""
    set_light(color="orange", duration=2.0)
    play_sound(sound="beep")
    wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.5)
    wait_until_aside()
    move_forward(distance=4.5, speed=0.6)
