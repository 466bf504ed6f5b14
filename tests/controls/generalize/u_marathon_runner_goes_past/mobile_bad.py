def u_marathon_runner_goes_past():
    """Drives out from behind the table towards the runner to cheer (wrong: it leaves its spot)."""
    p = wait_for_person(max_distance=4.0, timeout=10.0)
    if p is None:
        return
    say(text="Come on, keep going!")
    move_forward(distance=1.0)
