def v_stop_in_red_go_in_green():
    """Says both words in red (forgets to switch to green)."""
    set_light(color="red")
    say(text="Stop")
    say(text="Go")
    lights_off()
