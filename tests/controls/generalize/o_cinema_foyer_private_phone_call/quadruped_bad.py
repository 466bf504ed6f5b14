def o_cinema_foyer_private_phone_call():
    """Mixes up the sides and twists to the left, towards the person (wrong: to the right, away from them)."""
    set_body_pose(yaw=0.4)
    wait(seconds=10.5)
    stand()
