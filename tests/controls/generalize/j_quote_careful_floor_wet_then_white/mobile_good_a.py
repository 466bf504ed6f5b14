def j_quote_careful_floor_wet_then_white():
    """The quoted words, then two white blinks."""
    say(text="Careful: the floor's wet, so please, walk slowly!")
    set_light(color="white", pattern="blink", duration=1.0)
    wait(seconds=1.5)
