def p_numbered_orange_meter_slowly_beep():
    """Orange at 80 %, the metre in two slow halves, beep, then light off."""
    set_light(color="orange", brightness=0.8)
    move_forward(distance=0.5, speed=0.2)
    move_forward(distance=0.5, speed=0.2)
    play_sound(sound="beep")
    lights_off()
    wait(seconds=0.4)
