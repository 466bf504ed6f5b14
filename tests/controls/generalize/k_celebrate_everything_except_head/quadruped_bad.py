def k_celebrate_everything_except_head():
    """Lights, sound and a wiggle of the body, but no spin (wrong: a spin)."""
    set_leds(color="green", pattern="blink")
    play_sound(sound="happy")
    wave_front_leg(leg="left", times=2)
    wait(seconds=1.0)
    leds_off()
