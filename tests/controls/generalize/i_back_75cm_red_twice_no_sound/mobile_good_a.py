def i_back_75cm_red_twice_no_sound():
    """Drive 75 cm backwards, then two short red flashes with a dark gap."""
    move_forward(distance=-0.75)
    for i in range(2):
        set_light(color="red", duration=0.4)
        wait(seconds=0.8)
