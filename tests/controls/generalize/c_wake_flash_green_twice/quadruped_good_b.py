def c_wake_flash_green_twice():
    """Sit up, then stand, then blink green for one second (two flashes)."""
    sit(speed_scale=0.5)
    stand(speed_scale=0.5)
    set_leds(color="green", pattern="blink", duration=1.0)
    wait(seconds=1.2)
