def l_ask_room_204_wait_never_mind():
    """The question, three quiet seconds, then never mind."""
    say(text="Is anyone here waiting for room 204?")
    wait(seconds=3.0)
    say(text="OK, never mind!")
