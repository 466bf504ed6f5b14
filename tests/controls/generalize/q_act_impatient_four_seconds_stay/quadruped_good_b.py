def q_act_impatient_four_seconds_stay():
    """Shifts its body from side to side with a beep at each turn, for about four seconds."""
    for i in range(2):
        set_body_pose(yaw=0.3, roll=0.1)
        play_sound(sound="beep")
        wait(seconds=0.3)
        set_body_pose(yaw=-0.3, roll=-0.1)
        play_sound(sound="beep")
        wait(seconds=0.3)
    stand()
