<robot name="m"><link name="a"><visual><geometry><mesh filename="${HOME}/nope.stl" scale="0.001 0.001 0.001"/></geometry></visual></link></robot>
