def c_wake_flash_green_twice(times: int = 2):
    """Lift the head up, then two short green flashes."""
    tilt_head(angle=0.0, speed=1.0)
    for i in range(times):
        set_light(color="green", pattern="solid", duration=0.4)
        wait(seconds=0.8)
