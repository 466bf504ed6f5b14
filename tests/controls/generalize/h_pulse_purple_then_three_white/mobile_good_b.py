def h_pulse_purple_then_three_white():
    """A softer purple pulse for three seconds, then the white light blinking for a second and a half (three blinks)."""
    set_light(color="purple", pattern="pulse", brightness=0.8, duration=3.0)
    wait(seconds=3.0)
    lights_off()
    wait(seconds=0.3)
    set_light(color="white", pattern="blink", duration=1.5)
    wait(seconds=1.5)
