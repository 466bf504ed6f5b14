def x_four_flashes_any_colour_but_red_then_beep():
    """A 2 Hz green blink for two seconds (four flashes), then a beep."""
    set_leds(color="green", pattern="blink", duration=2.0)
    wait(seconds=2.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
