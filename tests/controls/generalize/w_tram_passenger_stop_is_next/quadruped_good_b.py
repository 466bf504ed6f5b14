def w_tram_passenger_stop_is_next():
    """Waves a paw at them to catch their attention while they talk."""
    wait(seconds=3.0)
    wave_front_leg(leg="right", times=2)
