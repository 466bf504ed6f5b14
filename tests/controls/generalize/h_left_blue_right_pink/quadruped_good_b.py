def h_left_blue_right_pink():
    """Turns the base left in blue, then right in pink, 2.5 s each, and back to the start heading."""
    set_leds(color="blue", brightness=0.7)
    rotate(angle=0.6)
    wait(seconds=2.5)
    set_leds(color="pink", brightness=0.7)
    rotate(angle=-1.2)
    wait(seconds=2.5)
    rotate(angle=0.6)
    leds_off()
