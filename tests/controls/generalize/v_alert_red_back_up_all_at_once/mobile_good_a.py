def v_alert_red_back_up_all_at_once():
    """Alert and red flash started, then the 0.3 m reverse at once."""
    play_sound(sound="alert")
    set_light(color="red", duration=0.6)
    move_forward(distance=-0.3)
    wait(seconds=0.3)
