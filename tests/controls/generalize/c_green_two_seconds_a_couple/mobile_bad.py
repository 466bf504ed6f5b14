def c_green_two_seconds_a_couple(times: int = 3):
    """Green glows of two seconds (wrong: three of them, not a couple)."""
    for i in range(times):
        set_light(color="green", pattern="solid", duration=2.0)
        wait(seconds=2.7)
