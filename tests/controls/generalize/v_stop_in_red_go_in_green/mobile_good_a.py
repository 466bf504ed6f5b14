def v_stop_in_red_go_in_green():
    """Red light, 'Stop'; green light, 'Go'."""
    set_light(color="red")
    say(text="Stop")
    set_light(color="green")
    say(text="Go")
    lights_off()
