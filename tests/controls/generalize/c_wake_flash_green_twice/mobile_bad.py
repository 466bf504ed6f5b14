def c_wake_flash_green_twice():
    """Two green flashes, then wake up (wrong: it flashes before it is up)."""
    for i in range(2):
        set_light(color="green", pattern="solid", duration=0.4)
        wait(seconds=0.8)
    tilt_head(angle=0.0, speed=1.0)
