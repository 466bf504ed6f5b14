def c_happy_twice_confused_once(times: int = 2):
    """Two happy sounds with a little bounce each, then a head cock and the confused sound."""
    for i in range(times):
        play_sound(sound="happy")
        set_body_pose(height=0.05, speed_scale=0.8)
        stand(speed_scale=0.8)
        wait(seconds=0.4)
    set_body_pose(roll=0.2, speed_scale=0.6)
    play_sound(sound="confused")
    wait(seconds=1.0)
    stand(speed_scale=0.6)
