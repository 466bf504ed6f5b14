def forward_one_and_a_half_metres_lights_off(distance: float = 1.5, speed: float = 0.5):
    """Walk ahead by `distance`, blinking the LEDs while walking."""
    set_leds(color="white", pattern="blink", brightness=0.8)
    walk(distance=distance, speed=speed)
    leds_off()
