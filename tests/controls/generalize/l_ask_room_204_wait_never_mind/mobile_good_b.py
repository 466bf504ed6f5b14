def l_ask_room_204_wait_never_mind(timeout: float = 3.0):
    """Asks, listens for an answer for three seconds, and gives up if none comes."""
    say(text="Is anyone here waiting for room 204?")
    answer = listen(timeout=timeout)
    if answer == "":
        say(text="OK, never mind!")
    else:
        say(text="Great, please follow me.")
