def u_marathon_runner_goes_past():
    """Cheers with the alert sound (wrong: an alarm, not a cheer)."""
    p = wait_for_person(max_distance=3.5, timeout=10.0)
    if p is None:
        return
    play_sound(sound="alert")
    wait(seconds=1.0)
    play_sound(sound="alert")
    wait(seconds=1.0)
