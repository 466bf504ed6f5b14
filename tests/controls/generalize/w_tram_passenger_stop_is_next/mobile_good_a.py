def w_tram_passenger_stop_is_next():
    """A couple of seconds in, politely cuts in to say their stop is next."""
    wait(seconds=2.0)
    say(text="Sorry to interrupt, but your stop is next!")
