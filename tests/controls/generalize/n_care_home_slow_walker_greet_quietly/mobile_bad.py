def n_care_home_slow_walker_greet_quietly():
    """Says good morning only (wrong: a greeting she can see)."""
    p = wait_for_person(max_distance=3.2, timeout=10.0)
    if p is None:
        return
    say(text="Good morning!")
    wait(seconds=1.0)
