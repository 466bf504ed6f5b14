def b_white_half_brightness(steps: int = 4):
    """Hold white at 0.55 brightness one second at a time for four seconds, then off."""
    for i in range(steps):
        set_leds(color="white", pattern="solid", brightness=0.55)
        wait(seconds=1.0)
    leds_off()
