def c_wake_flash_green_twice():
    """Wake slowly to a level head, then one second of 2 Hz green blinking (two flashes)."""
    look_forward(speed=0.8)
    wait(seconds=0.3)
    set_light(color="green", pattern="blink", duration=1.0)
    wait(seconds=1.2)
