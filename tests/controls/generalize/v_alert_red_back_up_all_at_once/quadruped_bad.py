def v_alert_red_back_up_all_at_once():
    """Backs up first and only then sounds the alert and flashes red."""
    walk(distance=-0.3)
    play_sound(sound="alert")
    set_leds(color="red", duration=0.6)
    wait(seconds=0.8)
