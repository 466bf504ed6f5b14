def u_marathon_runner_goes_past():
    """Waves a front paw and plays the happy sound as the runner comes close."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    wave_front_leg(leg="right", times=3)
