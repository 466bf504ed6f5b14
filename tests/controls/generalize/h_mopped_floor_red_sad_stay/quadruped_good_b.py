def wait_for_call(timeout: float = 5.0):
    """Return the person once they have started calling, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.speaking or p.last_said):
            return p
        wait(seconds=0.1)
    return None


def h_mopped_floor_red_sad_stay():
    """When called: the sad sound, a red pulse and a short droop of the body, staying where it is."""
    p = wait_for_call()
    if p is None:
        return
    play_sound(sound="sad")
    set_leds(color="red", pattern="pulse", duration=3.0)
    set_body_pose(pitch=0.2, height=-0.05, speed_scale=0.5)
    wait(seconds=2.0)
    stand()
