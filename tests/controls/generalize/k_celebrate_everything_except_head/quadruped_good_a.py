def k_celebrate_everything_except_head():
    """Blinking green LEDs, the happy sound, a full spin and a paw wave, the body pose kept still."""
    set_leds(color="green", pattern="blink")
    play_sound(sound="happy")
    rotate(angle=2 * math.pi)
    wave_front_leg(leg="right", times=2)
    leds_off()
