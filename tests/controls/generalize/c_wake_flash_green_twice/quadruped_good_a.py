def c_wake_flash_green_twice(times: int = 2):
    """Stand up, then two short green flashes."""
    stand(speed_scale=0.6)
    for i in range(times):
        set_leds(color="green", pattern="solid", duration=0.4)
        wait(seconds=0.8)
