def d_flash_pink_4x_then_dark():
    """Two seconds of 2 Hz pink blinking (four flashes), then the light off."""
    set_light(color="pink", pattern="blink", duration=2.0)
    wait(seconds=2.2)
    lights_off()
