def w_tram_passenger_stop_is_next():
    """A chime and a blinking yellow light a couple of seconds in."""
    wait(seconds=2.0)
    play_sound(sound="chime")
    set_leds(color="yellow", pattern="blink", duration=2.0)
    wait(seconds=2.0)
