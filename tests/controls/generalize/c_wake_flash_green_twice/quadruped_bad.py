def c_wake_flash_green_twice():
    """Two green flashes (wrong: it never gets up off the floor)."""
    for i in range(2):
        set_leds(color="green", pattern="solid", duration=0.4)
        wait(seconds=0.8)
