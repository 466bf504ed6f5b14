def i_pulse_purple_until_half_turn_clockwise():
    """A slower half turn right under a purple pulse, LEDs off once it is done."""
    set_leds(color="purple", pattern="pulse", brightness=0.8)
    rotate(angle=-math.pi, speed=0.6)
    wait(seconds=0.2)
    leds_off()
