def t_pink_two_blue_four_beep_at_change():
    """Dimmer timed lights, with the beep just before blue comes on."""
    set_leds(color="pink", brightness=0.6, duration=2.0)
    wait(seconds=2.0)
    play_sound(sound="beep")
    set_leds(color="blue", brightness=0.6, duration=4.0)
    wait(seconds=4.0)
