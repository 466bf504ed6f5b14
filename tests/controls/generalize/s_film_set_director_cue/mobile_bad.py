def s_film_set_director_cue():
    """Rolls forward a metre straight away (wrong: it moves before the cue)."""
    move_forward(distance=1.0, speed=0.4)
    wait(seconds=3.0)
