def q_stroller_catches_your_eye_cant_talk():
    """A short green glow and a chime as they pass close by, without turning."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    set_light(color="green", duration=1.5)
    play_sound(sound="chime")
    wait(seconds=1.5)
