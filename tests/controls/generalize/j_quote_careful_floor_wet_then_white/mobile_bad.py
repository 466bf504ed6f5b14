def j_quote_careful_floor_wet_then_white():
    """Blinks white twice first, then says the words (wrong order)."""
    set_light(color="white", pattern="blink", duration=1.0)
    wait(seconds=1.2)
    say(text="Careful: the floor's wet, so please, walk slowly!")
