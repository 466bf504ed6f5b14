def v_stop_in_red_go_in_green():
    """Each colour with its own duration around the words, a pause between."""
    set_light(color="red", duration=1.2)
    say(text="Stop!")
    wait(seconds=0.8)
    set_light(color="green", duration=1.2)
    say(text="Go!")
    wait(seconds=0.6)
