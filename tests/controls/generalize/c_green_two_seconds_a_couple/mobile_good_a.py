def c_green_two_seconds_a_couple(times: int = 2, seconds: float = 2.0):
    """Two timed green glows of two seconds, with a pause between them."""
    for i in range(times):
        set_light(color="green", pattern="solid", brightness=1.0, duration=seconds)
        wait(seconds=seconds)
        wait(seconds=0.7)
