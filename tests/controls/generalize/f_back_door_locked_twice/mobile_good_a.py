def f_back_door_locked_twice(times: int = 2):
    """The words twice, with a short pause, head still."""
    for i in range(times):
        say(text="The back door is locked.")
        wait(seconds=0.5)
