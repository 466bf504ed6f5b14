def l_ask_room_204_wait_never_mind():
    """Says never mind straight after the question (wrong: wait 3 secs first)."""
    say(text="Is anyone here waiting for room 204?")
    say(text="OK, never mind!")
